doaslam_add_test(MODULE dataset
  SRCS
    association_test.cpp
    calibration_test.cpp
    doa_groundtruth_test.cpp
    parser_fuzz_test.cpp
    scenario_test.cpp
    sequence_errors_test.cpp
    sequence_roundtrip_test.cpp
    text_parsers_test.cpp
    tum_slice_test.cpp
  LINK doaslam::dataset PkgConfig::SNDFILE)
