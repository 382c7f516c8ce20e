arrival_time: {relative: 0.6}
min_separation: {absolute: 0.05}
