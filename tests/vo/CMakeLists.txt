doaslam_add_test(MODULE vo
  SRCS
    synthetic_scene_vo_test.cpp
    tum_slice_vo_test.cpp
  LINK doaslam::core doaslam::dataset doaslam::eval)
