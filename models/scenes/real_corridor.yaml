# Fig. 5(b), the corridor: 4 cars in a 5 x 5 m arena, two lanes, cars in the same lane meeting head-on
# between two walls of two boxes each. `swarmnav scene --spec models/scenes/real_corridor.yaml -o
# models/scenes/real_corridor.xml` writes the committed scene; it equals `swarmnav scene --layout corridor
# --cars 4 --static-obstacles 4 --map 5 --seed 1 --policy models/policies/swarmnav_stage6.pt` but for the
# header comment (tests/sim/models_test.cc checks both). Format: models/scenes/README.md, "Writing a scene".
map: 5
layout: corridor
seed: 1
# The stage-6 policy (plugin/README.md, "Which policy each scene runs").
policy: models/policies/swarmnav_stage6.pt
cars:   # headings default to facing the goal: 0 for the left end, pi for the right end
  - {start: [-2.1, -0.175], goal: [2.1, -0.175]}
  - {start: [2.1, -0.175], goal: [-2.1, -0.175]}
  - {start: [-2.1, 0.175], goal: [2.1, 0.175]}
  - {start: [2.1, 0.175], goal: [-2.1, 0.175]}
obstacles:   # the walls, 0.1 m thick, 1.2 m apart inside, each side two 1.3 m boxes with a 0.2 m gap
  - {box: {pos: [-0.75, 0.65], size: [0.65, 0.05]}}
  - {box: {pos: [0.75, 0.65], size: [0.65, 0.05]}}
  - {box: {pos: [-0.75, -0.65], size: [0.65, 0.05]}}
  - {box: {pos: [0.75, -0.65], size: [0.65, 0.05]}}
