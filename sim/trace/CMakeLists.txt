# SPDX-License-Identifier: MIT
# rc2d::trace: reads the real-server physics traces (tests/data/physics/*.jsonl and their
# player handshakes) into physics states and commands, and replays them through the model.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(trace SOURCES ${SOURCES} PUBLIC_LINK rc2d::physics rc2d::params
             PRIVATE_LINK nlohmann_json::nlohmann_json)
