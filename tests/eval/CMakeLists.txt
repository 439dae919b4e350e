doaslam_add_test(MODULE eval
  SRCS doa_metrics_test.cpp leaderboard_test.cpp mask_metrics_test.cpp report_test.cpp trajectory_error_test.cpp
  LINK doaslam::eval)
# the report is opened in a headless browser when one is installed (scripts/setup.sh installs it)
find_program(DOASLAM_CHROMIUM NAMES chromium chromium-browser)
target_compile_definitions(eval_tests PRIVATE DOASLAM_CHROMIUM="$<$<BOOL:${DOASLAM_CHROMIUM}>:${DOASLAM_CHROMIUM}>")
