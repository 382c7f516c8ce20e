# pytest suites run by ctest with the project's Python environment (.venv/, scripts/setup.sh): hosts
# nobody here wrote (the official `mujoco` bindings of the pinned wheel) loading libswarmnav_mujoco.so.
set(SWARMNAV_TEST_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "the Python that runs tests/python")
if(NOT EXISTS ${SWARMNAV_TEST_PYTHON})
  message(WARNING "tests/python: ${SWARMNAV_TEST_PYTHON} is missing (scripts/setup.sh makes it): no Python tests")
  return()
endif()
add_test(NAME python.engine_plugin
         COMMAND ${SWARMNAV_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_engine_plugin.py)
set_tests_properties(python.engine_plugin PROPERTIES LABELS python TIMEOUT 600
  ENVIRONMENT "SWARMNAV_PLUGIN_LIB=$<TARGET_FILE:swarmnav_mujoco>;SWARMNAV_BIN=$<TARGET_FILE:swarmnav>;SWARMNAV_ROOT=${PROJECT_SOURCE_DIR};MUJOCO_GL=osmesa;OPENBLAS_NUM_THREADS=1")
# The swarmnav package (python/): PettingZoo's API tests, equality with swarmnav eval, bad arguments.
if(TARGET swarmnav_python)
  add_test(NAME python.envs
           COMMAND ${SWARMNAV_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_python_envs.py)
  set_tests_properties(python.envs PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SWARMNAV_BIN=$<TARGET_FILE:swarmnav>;SWARMNAV_ROOT=${PROJECT_SOURCE_DIR};OPENBLAS_NUM_THREADS=1")
endif()
if(TARGET swarmnav_python)
  # The Python example runs and its policy episode succeeds.
  add_test(NAME python.examples COMMAND ${SWARMNAV_TEST_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/random_agents.py)
  set_tests_properties(python.examples PROPERTIES LABELS python WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PASS_REGULAR_EXPRESSION "policy: success after 107 steps, 10/10 arrived"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OPENBLAS_NUM_THREADS=1")
endif()
if(TARGET swarmnav_python)
  # `pip install .` into a fresh virtual environment (pyproject.toml) gives a working package.
  add_test(NAME python.pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${SWARMNAV_TEST_PYTHON} ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pip_install PROPERTIES LABELS python TIMEOUT 900 COST 10000)  # the longest: start it first
endif()
