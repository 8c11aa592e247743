# SPDX-License-Identifier: MIT
# Skills: the intercept family (skills/intercept) and later go-to, kick, dribble, catch.
file(GLOB_RECURSE RC2D_SKILLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(skills SOURCES ${RC2D_SKILLS_SOURCES} PUBLIC_LINK rc2d::physics)
# The learnt policy's default model (models/) when the working directory is not the repository.
target_compile_definitions(rc2d_skills PRIVATE RC2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET rc2d::valuefn)
  target_link_libraries(rc2d_skills PUBLIC rc2d::valuefn)
endif()
