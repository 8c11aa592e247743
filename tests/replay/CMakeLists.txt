# SPDX-License-Identifier: MIT
if(TARGET rc2d::replay)
  file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  list(REMOVE_ITEM UNIT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/skill_replay_test.cpp)
  rc2d_test(test_replay LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::replay)
  # The skill regression replays the cut-down match with mb and omni (a few seconds).
  if(TARGET rc2d::skills AND TARGET rc2d::learning)
    rc2d_test(test_replay_skill LABEL unit SOURCES skill_replay_test.cpp LIBS rc2d::replay)
  endif()
endif()
