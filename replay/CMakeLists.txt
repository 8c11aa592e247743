# SPDX-License-Identifier: MIT
# rc2d::replay: game log (.rcg v4-v6) and text log (.rcl) readers, loose-ball situation
# extraction, the one-step physics fidelity check, and (when the skills and learning layers
# exist) the replay of recorded situations with an intercept policy.
file(GLOB RC2D_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(RC2D_REPLAY_LINK rc2d::physics rc2d::params rc2d::protocol ZLIB::ZLIB fmt::fmt)
if(TARGET rc2d::skills AND TARGET rc2d::learning)
  list(APPEND RC2D_REPLAY_LINK rc2d::skills rc2d::learning Threads::Threads)
  set(RC2D_REPLAY_WITH_SKILLS ON)
else()
  list(REMOVE_ITEM RC2D_REPLAY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/skill_replay.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/skill_report.cpp)
  set(RC2D_REPLAY_WITH_SKILLS OFF)
endif()
rc2d_library(replay SOURCES ${RC2D_REPLAY_SOURCES} PUBLIC_LINK ${RC2D_REPLAY_LINK})
if(RC2D_REPLAY_WITH_SKILLS)
  target_compile_definitions(rc2d_replay PUBLIC RC2D_REPLAY_WITH_SKILLS=1)
endif()
