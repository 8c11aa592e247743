# SPDX-License-Identifier: MIT
# rc2d::team: team play (formation, roles, kick planner, set plays, goalie) on a plain TeamView;
# no belief, no protocol. agent/team_play_adapter.* feeds it from the world model.
file(GLOB RC2D_TEAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(team SOURCES ${RC2D_TEAM_SOURCES} PUBLIC_LINK rc2d::skills rc2d::physics rc2d::geom rc2d::result
             PRIVATE_LINK tomlplusplus::tomlplusplus)
# formation.cpp includes the compiled-in config/formation.toml (cmake/Rc2dEmbedFormation.cmake).
target_include_directories(rc2d_team PRIVATE ${RC2D_GENERATED_INCLUDE_DIR})
