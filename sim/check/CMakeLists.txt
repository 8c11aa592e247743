# SPDX-License-Identifier: MIT
# rc2d::check: RC2D_ASSERT and its replaceable handler; a leaf of the layer graph.
rc2d_library(check SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/assert.cpp)
