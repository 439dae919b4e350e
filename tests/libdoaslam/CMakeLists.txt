doaslam_add_test(MODULE core
  SRCS
    audio/array_geometry_test.cpp
    audio/real_fft_test.cpp
    audio/resample_test.cpp
    fusion/azimuth_projection_test.cpp
    fusion/sound_zone_test.cpp
    geometry/pinhole_camera_test.cpp
  LINK doaslam::core)
