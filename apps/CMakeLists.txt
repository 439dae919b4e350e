add_executable(doaslam
  src/main.cpp
  src/doa_command.cpp
  src/eval_command.cpp
  src/info_command.cpp
  src/rir_command.cpp)
target_link_libraries(doaslam PRIVATE doaslam::dataset doaslam::eval nlohmann_json::nlohmann_json doaslam::sim CLI11::CLI11)
doaslam_target_defaults(doaslam)
