add_executable(keys_test scene_keys_test.cc scene_settings_test.cc)
target_link_libraries(keys_test PRIVATE swarmnav_keys swarmnav_onboard GTest::gtest_main)
gtest_discover_tests(keys_test)
# Every key is named once, in its row of the table: no other source of src/ or plugin/ spells one.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME keys.named_once
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/key_names_once.py $<TARGET_FILE:swarmnav>
                   ${PROJECT_SOURCE_DIR})
endif()
