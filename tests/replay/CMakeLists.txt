# SPDX-License-Identifier: MIT
if(TARGET rc2d::replay)
  file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  rc2d_test(test_replay LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::replay)
endif()
