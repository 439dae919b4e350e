# Fusion on simulated sequences: renders short built-in scenarios (OSMesa), so labelled render;
# the methods run through the same runner as `doaslam run` (apps/src/method_runner.cpp).
doaslam_add_test(MODULE fusion_sim
  SRCS
    doa_estimates_test.cpp
    simulated_fusion_test.cpp
    ${PROJECT_SOURCE_DIR}/apps/src/method_runner.cpp
    ${PROJECT_SOURCE_DIR}/apps/src/cli_util.cpp
    ${PROJECT_SOURCE_DIR}/apps/src/mask_evaluation.cpp
    ${PROJECT_SOURCE_DIR}/apps/src/progress_bar.cpp
  LINK doaslam::sim doaslam::dataset doaslam::eval
  LABELS render)
target_include_directories(fusion_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/src)
