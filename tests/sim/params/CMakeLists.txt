# SPDX-License-Identifier: MIT
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
rc2d_test(test_params LABEL unit SOURCES ${UNIT_SOURCES}
          LIBS rc2d::params nlohmann_json::nlohmann_json)
