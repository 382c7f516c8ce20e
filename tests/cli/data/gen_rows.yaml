rows:
  - {name: corridor 10x10 4, layout: corridor, map: 10, robots: 4}
  - {name: circle 8x8 6/2 fast noisy, layout: circle, map: 8, robots: 6, obstacles: 2, obstacle_speed: [0.5, 1.0], sensing_noise: 0.05}
