doaslam_add_test(MODULE eval
  SRCS doa_metrics_test.cpp leaderboard_test.cpp mask_metrics_test.cpp report_test.cpp trajectory_error_test.cpp
  LINK doaslam::eval)
