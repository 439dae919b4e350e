# compiler, build type and flags for `doaslam bench` and the leaderboard (src/machine_facts.cpp):
# the cache's flags, the build type's, and the options every target gets (-march=native, sanitizers)
set(DOASLAM_BUILD_TYPE_NAME "${CMAKE_BUILD_TYPE}")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _doaslam_build_type_upper)
get_property(_doaslam_dir_options DIRECTORY PROPERTY COMPILE_OPTIONS)
list(JOIN _doaslam_dir_options " " _doaslam_dir_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_doaslam_build_type_upper}} ${_doaslam_dir_options}"
       DOASLAM_BUILD_CXX_FLAGS)
configure_file(src/build_facts.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_facts.hpp @ONLY)

# the method runner of `doaslam run` and the leaderboard, which the fusion tests drive directly
# (tests/fusion_sim)
add_library(doaslam_runner STATIC
  src/cli_util.cpp
  src/mask_evaluation.cpp
  src/method_runner.cpp
  src/progress_bar.cpp)
target_include_directories(doaslam_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(doaslam_runner PUBLIC doaslam::dataset doaslam::eval doaslam::sim CLI11::CLI11)
doaslam_target_defaults(doaslam_runner)
target_precompile_headers(doaslam_runner PRIVATE ${DOASLAM_PRECOMPILED_HEADERS} <CLI/CLI.hpp>)

add_executable(doaslam
  src/main.cpp
  src/bench_command.cpp
  src/eval_command.cpp
  src/doa_command.cpp
  src/info_command.cpp
  src/leaderboard_command.cpp
  src/machine_facts.cpp
  src/rir_command.cpp
  src/run_command.cpp
  src/simulate_command.cpp)
target_link_libraries(doaslam PRIVATE doaslam_runner nlohmann_json::nlohmann_json)
target_include_directories(doaslam PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
doaslam_target_defaults(doaslam)
# CLI11 alone takes about 7 s to parse, nlohmann/json 2.6 s (GCC 12)
target_precompile_headers(doaslam PRIVATE ${DOASLAM_PRECOMPILED_HEADERS} <CLI/CLI.hpp>
                          <nlohmann/json.hpp>)
