doaslam_add_test(MODULE eval
  SRCS trajectory_error_test.cpp
  LINK doaslam::eval)
