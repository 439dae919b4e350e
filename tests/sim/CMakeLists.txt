doaslam_add_test(MODULE sim
  SRCS
    array_synthesis_test.cpp
    diffuse_noise_test.cpp
    noise_test.cpp
    rir_test.cpp
    robot_noise_test.cpp
    sensor_model_test.cpp
    shoebox_room_test.cpp
  LINK doaslam::sim)
