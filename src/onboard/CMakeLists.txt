# One car's onboard pipeline (MuJoCo-free): localisation and perception in, the hand-written stages
# around the planner (StuckEscape, KeepRight, GoalApproach, SafetyFilter), the Ackermann controller,
# and OnboardPipeline, which runs them in order. What only the car uses; src/control has what both
# worlds share.
add_library(swarmnav_onboard STATIC goal_approach.cc safety_filter.cc stuck_escape.cc keep_right.cc onboard_pipeline.cc)
target_link_libraries(swarmnav_onboard PUBLIC swarmnav_perception swarmnav_planners swarmnav_control swarmnav_core)
