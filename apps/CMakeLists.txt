# compiler, build type and flags for `doaslam bench` and the leaderboard (src/machine_facts.cpp):
# the cache's flags, the build type's, and the options every target gets (-march=native, sanitizers)
set(DOASLAM_BUILD_TYPE_NAME "${CMAKE_BUILD_TYPE}")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _doaslam_build_type_upper)
get_property(_doaslam_dir_options DIRECTORY PROPERTY COMPILE_OPTIONS)
list(JOIN _doaslam_dir_options " " _doaslam_dir_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_doaslam_build_type_upper}} ${_doaslam_dir_options}"
       DOASLAM_BUILD_CXX_FLAGS)
configure_file(src/build_facts.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_facts.hpp @ONLY)

add_executable(doaslam
  src/main.cpp
  src/bench_command.cpp
  src/cli_util.cpp
  src/eval_command.cpp
  src/doa_command.cpp
  src/info_command.cpp
  src/leaderboard_command.cpp
  src/machine_facts.cpp
  src/mask_evaluation.cpp
  src/method_runner.cpp
  src/progress_bar.cpp
  src/rir_command.cpp
  src/run_command.cpp
  src/simulate_command.cpp)
target_link_libraries(doaslam PRIVATE doaslam::dataset doaslam::eval nlohmann_json::nlohmann_json doaslam::sim CLI11::CLI11)
target_include_directories(doaslam PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
doaslam_target_defaults(doaslam)
