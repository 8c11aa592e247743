# SPDX-License-Identifier: MIT
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(physics SOURCES ${SOURCES} PUBLIC_LINK rc2d::params rc2d::pitch rc2d::geom rc2d::sexp
             rc2d::check)
