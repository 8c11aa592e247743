# SPDX-License-Identifier: MIT
# The team logic is pure: its tests compile the agent/team sources directly (not the whole
# rc2d::agent), so they need only params/physics headers. The world-model adapter is excluded.
file(GLOB TEAM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/agent/team/*.cpp)
list(FILTER TEAM_SOURCES EXCLUDE REGEX ".*_adapter\\.cpp$")
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER UNIT_SOURCES EXCLUDE REGEX ".*auto_policy_test\\.cpp$")
rc2d_test(test_team LABEL unit SOURCES ${UNIT_SOURCES} ${TEAM_SOURCES}
          LIBS rc2d::params rc2d::physics tomlplusplus::tomlplusplus)
target_include_directories(test_team PRIVATE ${PROJECT_SOURCE_DIR})

# The intercept arbiter `auto` (skills/intercept/auto_policy.*) against the real candidates.
if(TARGET rc2d::skills)
  rc2d_test(test_auto_policy LABEL unit SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/auto_policy_test.cpp
            LIBS rc2d::skills)
endif()
