# SPDX-License-Identifier: MIT
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(params SOURCES ${SOURCES} PUBLIC_LINK rc2d::geom rc2d::sexp)
