# Subcommands of the regress layer (MuJoCo): `swarmnav regress record | check`.
list(APPEND SWARMNAV_CLI_SOURCES ${CMAKE_CURRENT_LIST_DIR}/regress_cmd.cc)
list(APPEND SWARMNAV_CLI_LIBS swarmnav_regress)
