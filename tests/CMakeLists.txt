# SPDX-License-Identifier: MIT
# Tests mirror the sources: tests/<folder>/<file>_test.cpp, with the layer's folder path
# (tests/sim/physics, tests/net/protocol, tests/team, ...). Each leaf folder's CMakeLists.txt
# calls rc2d_test() once per ctest label.
file(GLOB RC2D_TEST_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
foreach(list ${RC2D_TEST_LISTS})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
