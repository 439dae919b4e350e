# doaslam_add_bench(NAME <name> SRCS ... LINK ...): one Google Benchmark program per area.
function(doaslam_add_bench)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;LINK" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LINK} benchmark::benchmark benchmark::benchmark_main)
  doaslam_target_defaults(${ARG_NAME})
endfunction()

doaslam_add_bench(NAME sim_bench SRCS sim_bench.cpp LINK doaslam::sim)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
doaslam_add_bench(NAME doa_bench SRCS doa_bench.cpp LINK doaslam::core)
doaslam_add_bench(NAME render_bench SRCS render_bench.cpp LINK doaslam::sim)
doaslam_add_bench(NAME vo_bench SRCS vo_bench.cpp LINK doaslam::core)
