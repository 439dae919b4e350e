doaslam_add_test(MODULE apps
  SRCS cli_test.cpp doa_cli_test.cpp leaderboard_cli_test.cpp run_cli_test.cpp
  LINK doaslam::dataset)
target_compile_definitions(apps_tests PRIVATE DOASLAM_BINARY="$<TARGET_FILE:doaslam>")
add_dependencies(apps_tests doaslam)
