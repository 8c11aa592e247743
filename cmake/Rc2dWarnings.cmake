# SPDX-License-Identifier: MIT
# Warnings and sanitizers through INTERFACE targets, never global flags.
add_library(rc2d_warnings INTERFACE)
add_library(rc2d::warnings ALIAS rc2d_warnings)
target_compile_options(rc2d_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wnon-virtual-dtor>
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)

add_library(rc2d_sanitize INTERFACE)
add_library(rc2d::sanitize ALIAS rc2d_sanitize)
if(RC2D_SANITIZE)
  target_compile_options(rc2d_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rc2d_sanitize INTERFACE -fsanitize=address,undefined)
endif()
