find_package(Threads REQUIRED)

doaslam_add_library(NAME sim
  SRCS
    src/array_synthesis.cpp
    src/diffuse_noise.cpp
    src/direct_path.cpp
    src/mic_directivity.cpp
    src/noise.cpp
    src/reflections.cpp
    src/rir.cpp
    src/robot_noise.cpp
    src/sensor_model.cpp
    src/shoebox_room.cpp
    src/trajectory_sampling.cpp
  PUBLIC_LINK doaslam::dataset doaslam::core
  PRIVATE_LINK Threads::Threads)
