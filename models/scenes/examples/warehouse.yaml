# A user-style scene: four cars crossing a 6 x 6 m warehouse aisle between two shelves, around a pillar,
# with one worker walking along the upper shelf and one visitor walking at random.
#   swarmnav scene --spec models/scenes/examples/warehouse.yaml -o warehouse.xml
#   swarmnav rollout warehouse.xml --planner orca --seconds 20 --out runs/warehouse
# Format (every field, unit and default): models/scenes/README.md, "Writing a scene".
map: 6                      # arena side L [m]: the arena is [-3, 3] x [-3, 3]
seed: 7                     # recorded as swarmnav/seed; seeds of the runs are rollout's --seed
cars:                       # name: default car<i>; heading: default towards the goal [rad]
  - {name: picker_a, start: [-2.5, -0.8], goal: [2.5, 0.8]}
  - {name: picker_b, start: [2.5, -0.8], goal: [-2.5, 0.8]}
  - {start: [-2.5, 0.8], goal: [2.5, -0.8]}
  - {start: [2.5, 0.8], goal: [-2.5, -0.8], heading: 3.14159265}
obstacles:                  # 0.5 m tall; box size = half extents [m]
  - {box: {pos: [0, 1.8], size: [1.2, 0.15]}}     # upper shelf
  - {box: {pos: [0, -1.8], size: [1.2, 0.15]}}    # lower shelf
  - {cylinder: {pos: [0, 0], radius: 0.2}}        # pillar
pedestrians:
  - {name: worker, start: [-1.5, 1.3], mode: waypoints, waypoints: [[-1.5, 1.3], [1.5, 1.3]], speed: 0.4}
  - {name: visitor, start: [1.2, -1.2], mode: random}
keys:                       # any plugin key, without swarmnav/
  sensing/max_neighbors: 6  # the planner sees the 6 nearest neighbours (default 10)
