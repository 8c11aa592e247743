# SPDX-License-Identifier: MIT
# rc2d_test(NAME LABEL <unit|golden|determinism|net|slow> SOURCES ... LIBS ...)
# One GoogleTest executable per call; every test in it gets the ctest label. Tests find the
# bundled data through RC2D_TEST_DATA_DIR (tests/data), never outside the repository.
function(rc2d_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Test helpers are included as "tests/<layer>/<helper>.h"; tests see library headers only
  # through the layers they link, like any other target.
  rc2d_include_root(rc2d_tests tests root)
  target_include_directories(${name} PRIVATE ${root})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                        rc2d::warnings rc2d::sanitize)
  target_compile_definitions(${name} PRIVATE
    RC2D_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    RC2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RC2D_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()
