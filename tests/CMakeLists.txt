# SPDX-License-Identifier: MIT
# Tests mirror the sources: tests/<folder>/<file>_test.cpp. Each folder's CMakeLists.txt calls
# rc2d_test() once per ctest label.
file(GLOB RC2D_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${RC2D_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
