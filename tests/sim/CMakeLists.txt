doaslam_add_test(MODULE sim
  SRCS
    array_synthesis_test.cpp
    body_overlap_test.cpp
    depth_noise_test.cpp
    diffuse_noise_test.cpp
    noise_test.cpp
    option_bounds_test.cpp
    planar_motion_test.cpp
    rir_test.cpp
    robot_noise_test.cpp
    scenario_motion_test.cpp
    sensor_model_test.cpp
    shoebox_room_test.cpp
  LINK doaslam::sim)

# GL-dependent tests (OSMesa); skip with ctest -LE render
doaslam_add_test(MODULE render
  SRCS
    renderer_test.cpp
    sequence_generator_test.cpp
    simulate_cli_test.cpp
  LINK doaslam::sim
  LABELS render)
target_compile_definitions(render_tests PRIVATE DOASLAM_BINARY="$<TARGET_FILE:doaslam>")
add_dependencies(render_tests doaslam)
