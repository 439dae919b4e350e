# Fusion on simulated sequences: renders short built-in scenarios (OSMesa), so labelled render;
# the methods run through the same runner as `doaslam run` (apps/src/method_runner.cpp).
doaslam_add_test(MODULE fusion_sim
  SRCS
    doa_estimates_test.cpp
    simulated_fusion_test.cpp
  LINK doaslam_runner
  LABELS render)
