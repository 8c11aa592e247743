# SPDX-License-Identifier: MIT
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
rc2d_test(test_protocol LABEL unit SOURCES ${UNIT_SOURCES} transcripts.cpp
          LIBS rc2d::protocol nlohmann_json::nlohmann_json)
