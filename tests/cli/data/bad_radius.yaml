world:
  robot_radius: 1e6
