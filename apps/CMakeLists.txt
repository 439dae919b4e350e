add_executable(doaslam
  src/main.cpp
  src/eval_command.cpp
  src/doa_command.cpp
  src/info_command.cpp
  src/leaderboard_command.cpp
  src/method_runner.cpp
  src/progress_bar.cpp
  src/rir_command.cpp
  src/run_command.cpp
  src/simulate_command.cpp)
target_link_libraries(doaslam PRIVATE doaslam::dataset doaslam::eval nlohmann_json::nlohmann_json doaslam::sim CLI11::CLI11)
doaslam_target_defaults(doaslam)
