find_package(Threads REQUIRED)
find_package(mujoco REQUIRED)
# Debian's mujoco package config lists /usr/include/libqhull_r/, which only libqhull-dev provides
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER mujoco_includes EXCLUDE REGEX "libqhull_r")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_includes}")
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

doaslam_add_library(NAME sim
  SRCS
    src/array_synthesis.cpp
    src/body_overlap.cpp
    src/depth_noise.cpp
    src/diffuse_noise.cpp
    src/direct_path.cpp
    src/mic_directivity.cpp
    src/noise.cpp
    src/planar_motion.cpp
    src/procedural_texture.cpp
    src/reflections.cpp
    src/renderer.cpp
    src/rir.cpp
    src/robot_noise.cpp
    src/scenario_audio.cpp
    src/scenario_motion.cpp
    src/scene_model.cpp
    src/sensor_model.cpp
    src/sequence_generator.cpp
    src/shoebox_room.cpp
    src/trajectory_sampling.cpp
  PUBLIC_LINK doaslam::dataset doaslam::core
  PRIVATE_LINK Threads::Threads mujoco::mujoco PkgConfig::OSMESA)
# the image-source loop vectorises its square roots only when they need not set errno
# (a precompiled header made without that flag cannot serve it)
set_source_files_properties(src/rir.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                            SKIP_PRECOMPILE_HEADERS ON)
