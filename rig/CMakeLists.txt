# SPDX-License-Identifier: MIT
# rc2d::rig: real-server test rigs, above net/ and learning/ (the situation format): the
# offline-trainer intercept benchmark (pure trial state machine, start checks and statistics;
# the trainer link, process groups and the session as the I/O half). Independent of the
# player (worldmodel, skills, agent), so it benchmarks any agent.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(rig SOURCES ${SOURCES}
             PUBLIC_LINK rc2d::protocol rc2d::udp rc2d::params rc2d::learning
                         nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt)
