add_executable(doaslam
  src/main.cpp
  src/info_command.cpp)
target_link_libraries(doaslam PRIVATE doaslam::dataset CLI11::CLI11)
doaslam_target_defaults(doaslam)
