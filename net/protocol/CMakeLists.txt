# SPDX-License-Identifier: MIT
# rc2d::protocol: pure text protocol (messages, parser, command serialiser). No sockets.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(protocol SOURCES ${SOURCES} PUBLIC_LINK rc2d::params rc2d::physics rc2d::geom)
