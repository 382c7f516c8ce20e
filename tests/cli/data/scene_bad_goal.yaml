# cars[1].goal has one number: swarmnav scene --spec refuses it (cli.scene_spec_bad_goal).
map: 5
cars:
  - {start: [-2, 0], goal: [2, 0]}
  - {start: [2, 0], goal: [-2]}
