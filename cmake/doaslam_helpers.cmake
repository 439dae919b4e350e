# Shared CMake functions: target defaults and test registration.

if(DOASLAM_SANITIZE)
  add_compile_options(-fsanitize=${DOASLAM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DOASLAM_SANITIZE})
endif()

# Every translation unit of the project sees the same instruction set, so Eigen's alignment and
# vector paths agree across libraries, tests and programs.
if(DOASLAM_NATIVE)
  add_compile_options(-march=native)
endif()

# Headers most translation units include, directly or through doaslam's own headers (Eigen and
# OpenCV's core take 3 s each to parse); compiled once per target (target_precompile_headers).
set(DOASLAM_PRECOMPILED_HEADERS <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp>)

# Language standard, warnings and debug-only NaN initialisation of Eigen matrices.
function(doaslam_target_defaults tgt)
  target_compile_features(${tgt} PUBLIC cxx_std_20)
  set_target_properties(${tgt} PROPERTIES CXX_EXTENSIONS OFF)
  # designated initialisers that leave fields at their defaults are the intended idiom
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Wconversion -pedantic -Wno-missing-field-initializers)
  # GCC 12 reports -Wrestrict false positives on std::string concatenation at -O2/-O3 (GCC bug
  # 105651, fixed in GCC 13), and -Wstringop-overflow and -Warray-bounds ones from the same
  # inlined memcpy once the standard headers come from a precompiled header
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${tgt} PRIVATE -Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
    # ... and -Wmaybe-uninitialized inside its own AVX-512 intrinsics headers (_mm512_undefined_*,
    # GCC bug 105593, fixed in GCC 12.3), which Eigen's AVX-512 code paths inline
    if(DOASLAM_NATIVE)
      target_compile_options(${tgt} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
  if(DOASLAM_WERROR)
    target_compile_options(${tgt} PRIVATE -Werror)
  endif()
  target_compile_definitions(${tgt} PRIVATE $<$<CONFIG:Debug>:EIGEN_INITIALIZE_MATRICES_BY_NAN>)
endfunction()

# doaslam_add_library(NAME <name> SRCS ... PUBLIC_LINK ... PRIVATE_LINK ...)
# Creates doaslam_<name> with alias doaslam::<name>, exposing only its own include/ directory.
function(doaslam_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(doaslam_${ARG_NAME} ${ARG_SRCS})
  add_library(doaslam::${ARG_NAME} ALIAS doaslam_${ARG_NAME})
  target_include_directories(doaslam_${ARG_NAME}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(doaslam_${ARG_NAME} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  doaslam_target_defaults(doaslam_${ARG_NAME})
  target_precompile_headers(doaslam_${ARG_NAME} PRIVATE ${DOASLAM_PRECOMPILED_HEADERS})
endfunction()

# doaslam_add_test(MODULE <module> NAME <name> SRCS ... LINK ... [LABELS ...])
# Registers one gtest binary per module; each test case becomes a ctest named <module>/<Suite.Case>.
# Tests run from the repository root, so shared data is reached as ../shared/data/... .
function(doaslam_add_test)
  cmake_parse_arguments(ARG "" "MODULE" "SRCS;LINK;LABELS" ${ARGN})
  set(tgt ${ARG_MODULE}_tests)
  add_executable(${tgt} ${ARG_SRCS})
  target_link_libraries(${tgt} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  target_include_directories(${tgt} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  doaslam_target_defaults(${tgt})
  target_precompile_headers(${tgt} PRIVATE ${DOASLAM_PRECOMPILED_HEADERS} <gtest/gtest.h>)
  include(GoogleTest)
  gtest_discover_tests(${tgt}
    TEST_PREFIX "${ARG_MODULE}/"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_MODULE};${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()
