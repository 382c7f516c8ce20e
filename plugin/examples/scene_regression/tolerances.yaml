# Per-metric tolerances of `swarmnav regress check` (defaults shown in src/regress/compare.h); a drift is
# allowed up to max(absolute, relative x recorded value).
arrival_time: {relative: 0.05, absolute: 0.5}   # each car's arrival time [s], either way
path_length: {relative: 0.05, absolute: 0.2}    # each car's path length [m], either way
min_separation: {absolute: 0.05}                # smallest car-car distance [m], a decrease
safety_interventions: {relative: 0.5, absolute: 5}  # safety-filter control steps, an increase
