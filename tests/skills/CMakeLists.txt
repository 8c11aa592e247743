# SPDX-License-Identifier: MIT
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
rc2d_test(test_skills LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::skills rc2d::physics)
