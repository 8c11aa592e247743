# SPDX-License-Identifier: MIT
# The player's brain wiring and perception (agent/perception.*, agent/team_play_adapter.*).
rc2d_test(test_agent LABEL unit SOURCES perception_test.cpp team_play_test.cpp coach_session_test.cpp
          LIBS rc2d::agent)
target_include_directories(test_agent PRIVATE ${PROJECT_SOURCE_DIR}/tests/worldmodel)
# Real-server cycles (a recorded fullstate session) through the player's and eval's decisions.
rc2d_test(test_agent_golden LABEL golden SOURCES decision_replay_test.cpp LIBS rc2d::agent)
