# SPDX-License-Identifier: MIT
# rc2d::worldmodel: the agent's belief (self localisation, ball estimation, prediction).
file(GLOB RC2D_WORLDMODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(worldmodel SOURCES ${RC2D_WORLDMODEL_SOURCES}
             PUBLIC_LINK rc2d::physics rc2d::pitch rc2d::protocol PRIVATE_LINK Eigen3::Eigen)
