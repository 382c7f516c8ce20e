rows:
  - {name: a, layout: circle, map: 8, robots: 6, obstacle: 2}
