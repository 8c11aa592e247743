# SPDX-License-Identifier: MIT
rc2d_library(geom)
add_subdirectory(params)
add_subdirectory(physics)
add_subdirectory(trace)
# The agent's belief (self localisation, ball estimation, prediction) lives in this folder.
file(GLOB RC2D_WORLDMODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(RC2D_WORLDMODEL_SOURCES)
  rc2d_library(worldmodel SOURCES ${RC2D_WORLDMODEL_SOURCES}
               PUBLIC_LINK rc2d::physics rc2d::protocol PRIVATE_LINK Eigen3::Eigen)
endif()
