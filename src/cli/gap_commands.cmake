# Subcommands of the gap layer (MuJoCo): `swarmnav gap`.
list(APPEND SWARMNAV_CLI_SOURCES ${CMAKE_CURRENT_LIST_DIR}/gap_cmd.cc)
list(APPEND SWARMNAV_CLI_LIBS swarmnav_gap)
