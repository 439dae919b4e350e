configure_file(include/doaslam/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/doaslam/version.hpp @ONLY)

doaslam_add_library(NAME core
  SRCS
    src/error.cpp
    src/audio/array_geometry.cpp
    src/audio/real_fft.cpp
    src/audio/resample.cpp
    src/audio/stft.cpp
    src/doa/candidate_grid.cpp
    src/doa/cgmm.cpp
    src/doa/doa_localizer.cpp
    src/doa/dp_block_batch.cpp
    src/doa/dprtf_estimator.cpp
    src/doa/dprtf_localizer.cpp
    src/doa/gcc_phat.cpp
    src/doa/make_localizer.cpp
    src/doa/music.cpp
    src/doa/peak_picker.cpp
    src/doa/srp_phat.cpp
    src/fusion/azimuth_projection.cpp
    src/fusion/doa_time_association.cpp
    src/fusion/level_surfaces.cpp
    src/fusion/method.cpp
    src/fusion/pipeline.cpp
    src/fusion/sound_zone.cpp
    src/fusion/source_surface.cpp
    src/fusion/zone_masker.cpp
    src/geometry/pinhole_camera.cpp
    src/vo/frame.cpp
    src/vo/local_ba.cpp
    src/vo/local_map.cpp
    src/vo/orb_extractor.cpp
    src/vo/orb_matcher.cpp
    src/vo/pnp_ransac.cpp
    src/vo/pose_optimizer.cpp
    src/vo/quadtree_spread.cpp
    src/vo/rgbd_odometry.cpp
    src/vo/tracking_steps.cpp
    src/vo/virtual_stereo.cpp
  PUBLIC_LINK Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE_LINK PkgConfig::SAMPLERATE PkgConfig::FFTW3F Ceres::ceres)
target_include_directories(doaslam_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
target_include_directories(doaslam_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
