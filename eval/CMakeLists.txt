doaslam_add_library(NAME eval
  SRCS
    src/assignment.cpp
    src/doa_metrics.cpp
    src/error_statistics.cpp
    src/leaderboard.cpp
    src/mask_metrics.cpp
    src/report.cpp
    src/svg_plot.cpp
    src/trajectory_error.cpp
    src/umeyama.cpp
  PUBLIC_LINK doaslam::dataset doaslam::core)
