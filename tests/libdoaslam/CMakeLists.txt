doaslam_add_test(MODULE core
  SRCS
    audio/array_geometry_test.cpp
    audio/real_fft_test.cpp
    audio/resample_test.cpp
    audio/stft_test.cpp
    doa/baselines_test.cpp
    doa/cgmm_test.cpp
    doa/dprtf_estimator_test.cpp
    doa/dprtf_localizer_test.cpp
    doa/peak_picker_test.cpp
    fusion/azimuth_projection_test.cpp
    fusion/doa_frame_queue_test.cpp
    fusion/level_surfaces_test.cpp
    fusion/pipeline_test.cpp
    fusion/sound_zone_test.cpp
    fusion/source_surface_test.cpp
    fusion/zone_masker_test.cpp
    geometry/pinhole_camera_test.cpp
    option_bounds_test.cpp
    vo/local_ba_test.cpp
    vo/local_map_test.cpp
    vo/orb_extractor_test.cpp
    vo/pnp_ransac_test.cpp
    vo/pose_optimizer_test.cpp
    ../support/alloc_counter.cpp
  LINK doaslam::core)

# the localiser in rooms rendered by the acoustics simulator
doaslam_add_test(MODULE doa_room
  SRCS doa/dprtf_room_test.cpp
  LINK doaslam::sim)
