# Subcommands of the keys layer (the scene-key table).
list(APPEND SWARMNAV_CLI_SOURCES keys_cmd.cc)
list(APPEND SWARMNAV_CLI_LIBS swarmnav_keys)
