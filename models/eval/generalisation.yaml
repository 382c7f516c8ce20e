# The generalisation table's rows (`swarmnav generalisation`): the paper's real-world scene kinds in the
# 2-D world. Each row is a scenario family (layout, map side L [m], robots, dynamic obstacles, static discs)
# and the world settings it changes: obstacle_speed [min, max] m/s (the config's: 0.1-0.3), sensing_noise
# (std. dev. [m] of every sensed position).
rows:
  - {name: random 10x10 20/5, layout: random, map: 10, robots: 20, obstacles: 5}
  - {name: random 20x20 30/10, layout: random, map: 20, robots: 30, obstacles: 10}
  - {name: corridor 10x10 10, layout: corridor, map: 10, robots: 10}
  - {name: corridor 10x10 10/2, layout: corridor, map: 10, robots: 10, obstacles: 2}
  - {name: circle 10x10 20/5 fast, layout: circle, map: 10, robots: 20, obstacles: 5, obstacle_speed: [0.5, 1.0]}
  - {name: circle 20x20 30/10 fast, layout: circle, map: 20, robots: 30, obstacles: 10, obstacle_speed: [0.5, 1.0]}
  - {name: circle 20x20 20/5 noise 5 cm, layout: circle, map: 20, robots: 20, obstacles: 5, sensing_noise: 0.05}
