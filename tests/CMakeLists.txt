add_subdirectory(libdoaslam)
add_subdirectory(dataset)
add_subdirectory(eval)
add_subdirectory(apps)
