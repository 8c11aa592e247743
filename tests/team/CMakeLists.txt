# SPDX-License-Identifier: MIT
# The team layer is pure (no belief, no protocol): its tests need only rc2d::team.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER UNIT_SOURCES EXCLUDE REGEX ".*auto_policy_test\\.cpp$")
rc2d_test(test_team LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::team)

# The intercept arbiter `auto` (skills/intercept/auto_policy.*) against the real candidates.
if(TARGET rc2d::skills)
  rc2d_test(test_auto_policy LABEL unit SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/auto_policy_test.cpp
            LIBS rc2d::skills)
endif()
