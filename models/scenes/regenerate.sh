#!/usr/bin/env bash
# Regenerates every committed scene, the car and the pedestrian model from their sources.
# Usage: models/scenes/regenerate.sh [path/to/swarmnav]   (run from the repository root)
# tests/sim/models_test.cc regenerates the same files in memory and compares them byte for byte.
set -euo pipefail
SWARMNAV=${1:-build/bin/swarmnav}
"$SWARMNAV" urdf2mjcf models/cars/ackermann_car.urdf -o models/cars/ackermann_car.xml
"$SWARMNAV" scene --pedestrian-model -o models/obstacles/pedestrian.xml
# The paper's real-world scenarios (Fig. 5 a-d): 4 cars in a 5 x 5 m arena.
"$SWARMNAV" scene --layout random --cars 4 --static-obstacles 4 --map 5 --seed 1 -o models/scenes/real_random.xml
# The corridor, from its YAML spec (the same scene as `--layout corridor --cars 4 --static-obstacles 4
# --map 5 --seed 1 --policy models/policies/swarmnav_stage6.pt` but for the header comment). It runs the
# stage-6 policy, swarmnav_stage6.pt (stage6.pt of the curriculum; chosen on seeds 101-220:
# plugin/README.md, "Which policy each scene runs").
"$SWARMNAV" scene --spec models/scenes/real_corridor.yaml -o models/scenes/real_corridor.xml
"$SWARMNAV" scene --layout circle --cars 4 --static-obstacles 4 --map 5 --seed 1 -o models/scenes/real_circle_static.xml
"$SWARMNAV" scene --layout circle --cars 4 --pedestrians 2 --walk waypoints --map 5 --seed 1 \
  -o models/scenes/real_circle_pedestrians.xml
# Table II rows (map L, cars N_r, pedestrians N_o walking randomly), circle layout.
while read -r L N O; do
  "$SWARMNAV" scene --layout circle --cars "$N" --pedestrians "$O" --walk random --map "$L" --seed 1 \
    -o "models/scenes/circle_${L}x${L}_r${N}_o${O}.xml"
done <<'ROWS'
5 5 0
5 10 0
5 10 2
10 10 0
10 10 5
10 10 10
10 20 5
20 20 0
20 20 5
20 20 10
20 20 20
20 30 10
ROWS
# A user-style example spec (models/scenes/README.md, "Writing a scene").
"$SWARMNAV" scene --spec models/scenes/examples/warehouse.yaml -o models/scenes/examples/warehouse.xml
