# The analysis scripts' tests: Python standard library unittest, one ctest per test case.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(case
    CountsFoundDirectionsByLevelAndSeparation:test_counts_found_directions_by_level_and_separation
    CloseSourcesCountAsCrowdedAndFromLeavesOutTheWarmUp:test_close_sources_count_as_crowded_and_from_leaves_out_the_warm_up
    ALoneRobotHasNoOtherRobotNearIt:test_a_lone_robot_has_no_other_robot_near_it
    BadInputNamesTheFileAndLineAndExitsWith2:test_bad_input_names_the_file_and_line_and_exits_with_2)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 name)
  list(GET parts 1 method)
  add_test(NAME scripts/DoaMisses.${name}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/doa_misses_test.py DoaMisses.${method}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts/DoaMisses.${name} PROPERTIES LABELS scripts)
endforeach()
