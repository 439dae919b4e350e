doaslam_add_test(MODULE apps
  SRCS bench_cli_test.cpp cli_test.cpp doa_cli_test.cpp leaderboard_cli_test.cpp rir_cli_test.cpp
    run_cli_test.cpp run_odometry_options_cli_test.cpp
  LINK doaslam::dataset nlohmann_json::nlohmann_json)
target_compile_definitions(apps_tests PRIVATE DOASLAM_BINARY="$<TARGET_FILE:doaslam>"
                                              DOASLAM_NATIVE_BUILD=$<BOOL:${DOASLAM_NATIVE}>)
add_dependencies(apps_tests doaslam)
