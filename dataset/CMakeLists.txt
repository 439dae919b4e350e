doaslam_add_library(NAME dataset
  SRCS
    src/association.cpp
    src/atomic_file.cpp
    src/audio_io.cpp
    src/builtin_scenarios.cpp
    src/calibration.cpp
    src/doa_estimates.cpp
    src/doa_groundtruth.cpp
    src/doa_weights.cpp
    src/image_io.cpp
    src/objects.cpp
    src/rigid_transform.cpp
    src/scenario.cpp
    src/scenario_checks.cpp
    src/scenario_fields.cpp
    src/sequence.cpp
    src/sequence_info.cpp
    src/sequence_writer.cpp
    src/text_file.cpp
    src/text_lines.cpp
    src/trajectory_io.cpp
    src/tum_list.cpp
    src/yaml_util.cpp
  PUBLIC_LINK doaslam::core ${OpenCV_LIBS}
  PRIVATE_LINK yaml-cpp PkgConfig::SNDFILE)
target_include_directories(doaslam_dataset SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
