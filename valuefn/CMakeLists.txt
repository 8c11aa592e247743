# SPDX-License-Identifier: MIT
# Value functions for the learnt intercept (grid, case base kNN, MLP with RPROP) behind one
# interface, with a versioned, checksummed file format. No physics: pure function approximation.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(valuefn SOURCES ${SOURCES} PUBLIC_LINK Eigen3::Eigen rc2d::geom
             PRIVATE_LINK ZLIB::ZLIB nanoflann::nanoflann)
