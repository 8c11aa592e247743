# SPDX-License-Identifier: MIT
# Value functions for the learnt intercept (grid, case base kNN, MLP with RPROP) behind one
# interface, with a versioned, checksummed file format. No physics: pure function approximation.
file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(valuefn SOURCES ${SOURCES} PUBLIC_LINK Eigen3::Eigen rc2d::geom rc2d::result
             PRIVATE_LINK ZLIB::ZLIB nanoflann::nanoflann)
# The MLP's sigmoid loop vectorises only when the compiler may if-convert its clamp, i.e.
# assumes floating-point comparisons do not trap (changes no value; valuefn/mlp_value.cpp).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(mlp_value.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
