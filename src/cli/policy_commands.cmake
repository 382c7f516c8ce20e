# Subcommands of the policy layer (libtorch): `swarmnav train`, `swarmnav table3`, `swarmnav config-keys`.
list(APPEND SWARMNAV_CLI_SOURCES ${CMAKE_CURRENT_LIST_DIR}/train_cmd.cc ${CMAKE_CURRENT_LIST_DIR}/table3_cmd.cc
     ${CMAKE_CURRENT_LIST_DIR}/config_keys_cmd.cc)
list(APPEND SWARMNAV_CLI_LIBS swarmnav_policy)
