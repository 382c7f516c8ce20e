# The scene-key table (every swarmnav/ key declared once, bound to its member of SceneSettings), the
# settings it reads into and the one typed reader of a scene's keys. MuJoCo-free; the settings hold the
# parameter structs of control, onboard and perception, whose defaults the table shows.
add_library(swarmnav_keys STATIC scene_keys.cc key_reader.cc scene_settings.cc)
target_link_libraries(swarmnav_keys PUBLIC swarmnav_core swarmnav_onboard)
