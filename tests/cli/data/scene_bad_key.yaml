# A plugin key with a value the plugin's own reader refuses (cli.scene_spec_bad_key).
map: 5
cars:
  - {start: [-2, 0], goal: [2, 0]}
keys:
  safety/range: -1
