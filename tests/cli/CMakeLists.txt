# The CLI's contract with users: bad input → one clear message on stderr and exit code 2, no output file.
set(SN $<TARGET_FILE:swarmnav>)
set(CHECK ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
function(swarmnav_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND bash ${CHECK} ${code} "${pattern}" ${SN} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 120)
endfunction()
swarmnav_cli_test(zero_robots 2 "--robots: must be >= 1" eval --robots 0 --trials 1)
swarmnav_cli_test(negative_map 2 "--map: must be > 0" eval --map -5 --trials 1)
swarmnav_cli_test(unknown_method 2 "unknown method 'foo'" eval --method foo)
swarmnav_cli_test(unreadable_config 2 "/nonexistent.yaml: config file not found" eval --config /nonexistent.yaml)
swarmnav_cli_test(config_is_a_directory 2 "/tmp: not a file" eval --config /tmp)
swarmnav_cli_test(not_a_number 2 "--trials" eval --trials many)
swarmnav_cli_test(zero_trials 2 "--trials: must be in [1, 1000000]" eval --trials 0)
swarmnav_cli_test(unknown_row 2 "--rows: '7x7/1' is not a Table II row" table2 --rows 7x7/1 --out /tmp/sn_cli_t2)
swarmnav_cli_test(bad_start_jitter 2 "--start-jitter: must be in [0, 1] m" eval --start-jitter -1 --trials 1)
swarmnav_cli_test(no_subcommand 2 "" )
swarmnav_cli_test(unknown_command 2 "unknown command 'frobnicate' (commands: " frobnicate)
swarmnav_cli_test(unknown_method_lists_all 2 "(expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)" eval --method orcaa)
# Hostile numbers (issue #19): each refused at once with the option or the file and field named.
swarmnav_cli_test(infinite_map 2 "--map: must be a finite size <= 10000 m" eval --map inf --trials 1)
swarmnav_cli_test(huge_map 2 "--map: must be a finite size <= 10000 m" eval --map 1e300 --trials 1)
swarmnav_cli_test(too_many_robots 2 "--robots: must be <= 10000" eval --robots 2000000000 --trials 1)
swarmnav_cli_test(too_many_trials 2 "--trials: must be in [1, 1000000]" eval --trials 2000000000)
swarmnav_cli_test(negative_seed 2 "--seed" eval --seed -1 --trials 1)
# 2^64 would saturate to 2^64 - 1 (another seed than asked for); the largest seed itself is a seed.
swarmnav_cli_test(seed_past_2_64 2 "must be at most 18446744073709551615 (2^64 - 1), got '18446744073709551616'"
                  eval --seed 18446744073709551616 --trials 1)
swarmnav_cli_test(seed_2_64_minus_1 0 "\"seed\": 18446744073709551615"
                  eval --seed 018446744073709551615 --trials 1 --robots 2 --json /dev/stdout)
# A leading zero is decimal, not octal (CLI11 alone read 010 as 8).
swarmnav_cli_test(seed_leading_zero 0 "\"seed\": 10," eval --seed 010 --trials 1 --robots 2 --json /dev/stdout)
swarmnav_cli_test(yaml_infinite_vmax 2 "bad_inf_vmax.yaml: table_i.v_max: must be a finite number"
                  eval --config tests/cli/data/bad_inf_vmax.yaml --trials 1)
swarmnav_cli_test(yaml_huge_dt 2 "bad_dt.yaml: world.dt: must be in [0.001, 1]" eval --config tests/cli/data/bad_dt.yaml --trials 1)
swarmnav_cli_test(yaml_huge_radius 2 "bad_radius.yaml: world.robot_radius: must be in [0.01, 5]"
                  eval --config tests/cli/data/bad_radius.yaml --trials 1)
swarmnav_cli_test(yaml_unknown_section 2 "reward_section.yaml: reward: unknown section"
                  eval --config tests/cli/data/reward_section.yaml --trials 1)
swarmnav_cli_test(help 0 "eval" --help)
# YAML files are read strictly: a key twice in one mapping, a second document (issue #39).
swarmnav_cli_test(yaml_duplicate_key 2 "duplicate_key.yaml: line 20: key 'table_i.mu' appears twice (first on line 19)"
                  eval --config tests/cli/data/duplicate_key.yaml --trials 1)
swarmnav_cli_test(yaml_two_documents 2 "two_documents.yaml: line 337: a second YAML document (one file holds one)"
                  eval --config tests/cli/data/two_documents.yaml --trials 1)
# Contradictory or ignored options are refused, naming both (issue #39).
swarmnav_cli_test(eval_policy_with_orca 2 "--policy and --method orca cannot be combined"
                  eval --method orca --policy models/policies/swarmnav.pt --trials 1)
swarmnav_cli_test(eval_jitter_not_circle 2 "--start-jitter moves the circle's starts; it does not apply to --layout random"
                  eval --layout random --start-jitter 0.05 --trials 1)
swarmnav_cli_test(bench_filter_matches_nothing 2 "--filter: 'no_such_benchmark' matches no benchmark"
                  bench --filter no_such_benchmark --no-policy)
if(SWARMNAV_WITH_MUJOCO)
  swarmnav_cli_test(rollout_policy_with_orca 2 "--policy and --planner orca cannot be combined"
                    rollout models/scenes/real_random.xml --policy models/policies/swarmnav.pt --planner orca --out /tmp/sn_cli_pol_orca)
  swarmnav_cli_test(rollout_table_policy_with_orca 2 "--policy and --planner orca cannot be combined"
                    rollout-table --policy models/policies/swarmnav.pt --planner orca --seeds 1 --out /tmp/sn_cli_rt_pol_orca)
  swarmnav_cli_test(regress_record_policy_with_rvo 2 "--policy and --planner rvo cannot be combined"
                    regress record --scenes models/scenes/real_random.xml --policy models/policies/swarmnav.pt --planner rvo -o /tmp/sn_cli_rr_pol_rvo.json)
  swarmnav_cli_test(rollout_set_seed 2 "--set seed=...: the run seed is given by --seed"
                    rollout models/scenes/real_random.xml --set "seed=5" --out /tmp/sn_cli_set_seed)
  swarmnav_cli_test(rollout_table_set_seed 2 "--set run_seed=...: the run seed is given by --seed"
                    rollout-table --seeds 2 --set "run_seed=5" --out /tmp/sn_cli_table_seed)
  swarmnav_cli_test(rollout_table_same_stem 2 "have the same name 'real_random' (the table's rows are named by it)"
                    rollout-table --scenes models/scenes/real_random.xml,models/scenes/examples/../real_random.xml --out /tmp/sn_cli_stem)
  swarmnav_cli_test(gap_same_stem 2 "have the same name 'real_random' (the study's results are named by it)"
                    gap --scenes models/scenes/real_random.xml,models/scenes/examples/../real_random.xml --out /tmp/sn_cli_gap_stem)
  swarmnav_cli_test(gap_layers_off_and_set 2 "--layers-off and --set safety/enabled=... cannot be combined"
                    gap --layers-off --set "safety/enabled=1" --seeds 1 --out /tmp/sn_cli_gap_layers)
  if(SWARMNAV_WITH_RENDER)
    swarmnav_cli_test(rollout_video_not_mp4 2 "--video: '/tmp/sn_cli_v.avi' must end in .mp4"
                      rollout models/scenes/real_random.xml --video /tmp/sn_cli_v.avi --out /tmp/sn_cli_avi)
  endif()
endif()
# The table commands write under out/tables unless told (never into the repository's media/ by default).
swarmnav_cli_test(table2_default_out 0 "out/tables" table2 --help)
if(SWARMNAV_WITH_MUJOCO)
  # The project's own models load and step: the bare car (no plugin, no goals) and the pedestrian.
  swarmnav_cli_test(check_car_model 0 "models/cars/ackermann_car.xml: ok, 250 steps to t=1 s" check models/cars/ackermann_car.xml --seconds 1)
  swarmnav_cli_test(check_pedestrian_model 0 "models/obstacles/pedestrian.xml: ok, 250 steps to t=1 s, max ncon 0, max nefc 0"
                    check models/obstacles/pedestrian.xml --seconds 1)
endif()
# A real evaluation: ORCA on the default row writes its JSON with the documented keys.
add_test(NAME cli.eval_json COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_json.sh ${SN})
set_tests_properties(cli.eval_json PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 300)
swarmnav_cli_test(bad_plot_extension 2 "must end in .png or .svg" eval --plot out.jpg --trials 1)
if(TARGET swarmnav_plot)
  # eval --plot draws trial 0: the PNG exists and starts with the PNG signature.
  add_test(NAME cli.eval_plot COMMAND bash -c
    "d=$(mktemp -d) && $<TARGET_FILE:swarmnav> eval --method orca --trials 1 --plot $d/p.png >/dev/null 2>&1 && head -c 8 $d/p.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'; rc=$?; rm -rf $d; exit $rc")
  set_tests_properties(cli.eval_plot PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 120)
endif()
if(TARGET swarmnav_policy)
  swarmnav_cli_test(table3_bad_map 2 "--map: 'x' is not a number" table3 --map 20,x --out /tmp/sn_cli_t3)
  swarmnav_cli_test(missing_policy 2 "nosuch.pt: checkpoint file not found" eval --method swarmnav --policy nosuch.pt --trials 1)
  swarmnav_cli_test(train_negative_lr 2 "bad_lr.yaml: training.lr_actor: must be in (0, 1]"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_lr.yaml --out /tmp/sn_cli_bad_lr)
  swarmnav_cli_test(train_too_many_minibatches 2 "bad_minibatches.yaml: training.minibatches: must be in [1, envs × rollout_steps = 1024]"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_minibatches.yaml --out /tmp/sn_cli_bad_mb)
  swarmnav_cli_test(train_huge_gru 2 "bad_gru.yaml: network.gru_hidden: must be in [1, 1024]"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_gru.yaml --out /tmp/sn_cli_bad_gru)
  swarmnav_cli_test(train_huge_envs 2 "bad_envs.yaml: training.envs: must be in [1, 256]"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_envs.yaml --out /tmp/sn_cli_bad_envs)
  swarmnav_cli_test(train_nan_log_std 2 "bad_log_std.yaml: network.log_std_init: must be a finite number"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_log_std.yaml --out /tmp/sn_cli_bad_ls)
  # train --out on a directory that holds a run (last.pt) refuses without --resume or --force.
  add_test(NAME cli.train_out_holds_a_run COMMAND bash -c
    "d=$(mktemp -d) && touch $d/last.pt && bash ${CHECK} 2 'already holds a training run (last.pt)' $<TARGET_FILE:swarmnav> train --out $d; rc=$?; rm -rf $d; exit $rc")
  set_tests_properties(cli.train_out_holds_a_run PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 120)
  swarmnav_cli_test(train_bad_margin 2 "stages[0].collision_margin: must be in [0, 1] m"
                    train --config ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_margin.yaml --out /tmp/sn_cli_bad_margin)
  swarmnav_cli_test(train_stop_after_zero 2 "--stop-after: Value 0 not in range 1 to 100000000"
                    train --stop-after 0 --out /tmp/sn_cli_stop0)
endif()
# More of issue #19's list: options, outputs and scenes refused with exit 2 and the option or key named.
swarmnav_cli_test(bench_bad_filter 2 "--filter: '([' is not a valid regular expression" bench --filter "([")
swarmnav_cli_test(table2_methods_named 2 "--methods: unknown method 'foo' (expected orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours)"
                  table2 --methods foo --out /tmp/sn_cli_t2m)
if(SWARMNAV_WITH_MUJOCO)
  swarmnav_cli_test(check_nan_seconds 2 "--seconds: must be a finite number" check --seconds nan models/scenes/real_random.xml)
  swarmnav_cli_test(check_nan_drive 2 "--drive: must be a finite speed" check --drive nan models/scenes/real_random.xml)
  swarmnav_cli_test(scene_too_many_cars 2 "--cars: must be <= 1000" scene --cars 100000 -o /tmp/sn_cli_many.xml)
  swarmnav_cli_test(scene_infinite_map 2 "--map: must be a finite size <= 10000 m" scene --map inf -o /tmp/sn_cli_inf.xml)
  swarmnav_cli_test(scene_cars_overlap 2 "--cars: 200 cars do not fit the 5 m map" scene --cars 200 --map 5 -o /tmp/sn_cli_overlap.xml)
  # scene --spec (models/scenes/README.md, "Writing a scene"): a bad field, a key the plugin refuses and an
  # option the spec also sets each exit 2 and write nothing; the example spec's scene runs.
  swarmnav_cli_test(scene_spec_bad_goal 2 "scene_bad_goal.yaml: cars[1].goal: must be a list of 2 finite numbers"
                    scene --spec tests/cli/data/scene_bad_goal.yaml -o /tmp/sn_cli_spec_goal.xml)
  swarmnav_cli_test(scene_spec_bad_key 2 "scene_bad_key.yaml: keys.safety/range must be >= 0 m (got -1)"
                    scene --spec tests/cli/data/scene_bad_key.yaml -o /tmp/sn_cli_spec_key.xml)
  swarmnav_cli_test(scene_spec_missing 2 "nosuch.yaml: scene spec file not found" scene --spec nosuch.yaml -o /tmp/sn_cli_spec_none.xml)
  swarmnav_cli_test(scene_spec_and_cars 2 "--spec and --cars cannot be combined"
                    scene --spec models/scenes/examples/warehouse.yaml --cars 3 -o /tmp/sn_cli_spec_cars.xml)
  add_test(NAME cli.scene_spec_rollout COMMAND bash -c
    "d=$(mktemp -d) && $<TARGET_FILE:swarmnav> scene --spec models/scenes/examples/warehouse.yaml -o $d/w.xml >/dev/null && $<TARGET_FILE:swarmnav> rollout $d/w.xml --planner orca --seconds 3 --out $d/run >/dev/null && test -s $d/run/metrics.json; rc=$?; rm -rf $d; exit $rc")
  set_tests_properties(cli.scene_spec_rollout PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 120
                       ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
  add_test(NAME cli.hostile_mjcf COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_mjcf.sh ${SN} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.hostile_mjcf PROPERTIES TIMEOUT 120)
endif()
if(TARGET swarmnav_policy)
  swarmnav_cli_test(train_huge_radius 2 "bad_radius.yaml: world.robot_radius: must be in [0.01, 5]"
                    train --config tests/cli/data/bad_radius.yaml --out /tmp/sn_cli_bad_radius)
  swarmnav_cli_test(train_out_not_creatable 2 "--out: /proc/sn_run: cannot create its lock"
                    train --config tests/mpi/tiny_train.yaml --out /proc/sn_run)
endif()
if(SWARMNAV_WITH_RENDER)
  swarmnav_cli_test(render_unwritable 2 "/proc/sn.png: cannot write the PNG" render -o /proc/sn.png models/scenes/real_random.xml)
  swarmnav_cli_test(rollout_huge_fps 2 "--fps: must be in (0, 240]"
                    rollout models/scenes/real_random.xml --fps 1e9 --frames /tmp/sn_cli_frames --out /tmp/sn_cli_fps)
  add_test(NAME cli.kill_video COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_video.sh ${SN} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.kill_video PROPERTIES TIMEOUT 120)
  # Recording a run (--video, --frames) leaves its trajectories and events byte for byte as they are.
  add_test(NAME cli.video_same_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/video_same_run.sh ${SN} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.video_same_run PROPERTIES TIMEOUT 300 ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()
# SIGKILLs at random instants of table2 never leave a mixed table (WriteFilesAtomic + RecoverCommit).
add_test(NAME cli.kill_table2 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_table2.sh ${SN})
set_tests_properties(cli.kill_table2 PROPERTIES TIMEOUT 180)
# The key reference (docs/scene-keys.md, plugin/README.md's attribute table) is `swarmnav keys`, the output
# files' reference (docs/output-files.md) `swarmnav schemas` (scripts/reference_docs.sh writes them).
add_test(NAME cli.reference_docs COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/reference_docs.sh --check ${SN})
# Every relative link of every tracked Markdown file names a file that exists.
add_test(NAME cli.doc_links COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/doc_links.py)
swarmnav_cli_test(keys_unknown 2 "keys: unknown key 'safety/rang'" keys safety/rang)
if(SWARMNAV_WITH_MUJOCO)
  # `--planner` lists every planner, the learned ones included (issue #18).
  swarmnav_cli_test(rollout_unknown_planner 2 "must be orca, rvo, pca, swarmnav, rl-rvo or rl-rvo-ours, not 'foo'"
                    rollout models/scenes/real_random.xml --planner foo --seconds 1 --out /tmp/sn_cli_rollout_pf)
endif()
add_test(NAME cli.one_custom_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_custom_reader.sh ${PROJECT_SOURCE_DIR})
# Every output file carries its schema and exactly the declared fields (README.md "Output files").
# Degenerate numbers and unbounded inputs (issue #39): refused at once, nothing run.
swarmnav_cli_test(bench_min_time_nan 2 "--min-time: must be a finite number of seconds in [0.001, 3600]" bench --min-time nan --no-policy)
swarmnav_cli_test(notes_from_dev_zero 2 "/dev/zero: not a regular file" table2 --rows 5x5/0 --trials 1 --methods orca --notes /dev/zero --out /tmp/sn_cli_notes)
swarmnav_cli_test(schemas_check_dev_zero 2 "/dev/zero: not a regular file" schemas --check /dev/zero)
# An alias inside its own anchor nests without end: refused at a fixed depth (the walk stays small).
swarmnav_cli_test(yaml_recursive_alias 2 "recursive_alias.yaml: line 1: 'world.inner[0].inner[0]"
                  eval --config tests/cli/data/recursive_alias.yaml --trials 1)
# yaml-cpp 0.7 never stops parsing a top-level quoted scalar followed by ',' (it allocates until memory
# runs out): refused by the parser's event budget, naming the line.
swarmnav_cli_test(yaml_parser_runaway 2 "yaml_runaway.yaml: line 1: the YAML parser does not come to an end"
                  eval --config tests/cli/data/yaml_runaway.yaml --trials 1)
swarmnav_cli_test(yaml_billion_laughs 2 "billion_laughs.yaml: more than 1000000 YAML nodes once aliases are expanded"
                  eval --config tests/cli/data/billion_laughs.yaml --trials 1)
swarmnav_cli_test(yaml_tiny_dt 2 "world.dt: must be in [0.001, 1]" eval --config tests/cli/data/tiny_dt.yaml --trials 1)
if(SWARMNAV_WITH_MUJOCO)
  swarmnav_cli_test(rollout_seconds_huge 2 "--seconds: must be a finite number of simulated seconds in [0, 1e6]"
                    rollout models/scenes/real_random.xml --seconds 1e308 --out /tmp/sn_cli_secs)
  swarmnav_cli_test(gap_seconds_nan 2 "--seconds: must be a finite number of simulated seconds"
                    gap --seconds nan --seeds 1 --out /tmp/sn_cli_gap_secs)
endif()
swarmnav_cli_test(yaml_sensing_noise 2 "bad_sensing_noise.yaml: world.sensing_noise: must be in [0, 1]"
                  eval --config tests/cli/data/bad_sensing_noise.yaml --trials 1)
swarmnav_cli_test(import_rl_rvo_output_dir 2 "-o: /proc/sn_cli_imp/a.pt: cannot create /proc/sn_cli_imp"
                  import-rl-rvo models/policies/rl_rvo_authors.pt -o /proc/sn_cli_imp/a.pt)
swarmnav_cli_test(train_stage_name_path 2 "bad_stage_name.yaml: stages[0].name: must be 1-64 letters, digits"
                  train --config tests/cli/data/bad_stage_name.yaml --out /tmp/sn_cli_stage_name)
add_test(NAME cli.output_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_paths.sh ${SN} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.output_paths PROPERTIES TIMEOUT 300)
add_test(NAME cli.generalisation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generalisation.sh ${SN} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.generalisation PROPERTIES TIMEOUT 300)
add_test(NAME cli.output_schemas COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_schemas.sh ${SN} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.output_schemas PROPERTIES TIMEOUT 300 ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
if(SWARMNAV_WITH_MUJOCO)
  swarmnav_cli_test(gap_seeds_zero 2 "--seeds: must be in [1, 10000]" gap --seeds 0 --out /tmp/sn_cli_gap0)
  swarmnav_cli_test(gap_bad_set 2 "option \"safety/rnage\" (--set or the host's options): unknown key"
                    gap --seeds 1 --seconds 1 --set "safety/rnage=1" --out /tmp/sn_cli_gap1)
endif()
# swarmnav import-rl-rvo (RL-RVO's authors' checkpoint): a file that is not their module, a missing one,
# and a config whose network is not theirs are each refused with the file and the field named.
swarmnav_cli_test(import_rl_rvo_not_theirs 2 "models/policies/swarmnav.pt: (root module): expected a .rnn_ac"
                  import-rl-rvo models/policies/swarmnav.pt -o /tmp/sn_cli_import.pt)
swarmnav_cli_test(import_rl_rvo_missing 2 "/nonexistent.pt: checkpoint file not found"
                  import-rl-rvo /nonexistent.pt -o /tmp/sn_cli_import.pt)
