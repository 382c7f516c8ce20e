rows:
  - {name: a, layout: circle, map: 8, robots: 6, obstacles: 2, obstacle_speed: [1.0, 0.5]}
