# The scene-key table (every swarmnav/ key declared once) and the one typed reader of a scene's keys.
# MuJoCo-free; the defaults it shows come from the parameter structs of control, onboard and perception.
add_library(swarmnav_keys STATIC scene_keys.cc custom_keys.cc)
target_link_libraries(swarmnav_keys PUBLIC swarmnav_core PRIVATE swarmnav_onboard)
