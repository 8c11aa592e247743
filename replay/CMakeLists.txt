# SPDX-License-Identifier: MIT
# rc2d::replay: game log (.rcg v4-v6) and text log (.rcl) readers, loose-ball situation
# extraction, skill replay over recorded situations and the one-step physics fidelity check.
file(GLOB RC2D_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(RC2D_REPLAY_LINK rc2d::physics rc2d::params ZLIB::ZLIB fmt::fmt)
foreach(layer skills learning)
  if(TARGET rc2d::${layer})
    list(APPEND RC2D_REPLAY_LINK rc2d::${layer})
  endif()
endforeach()
rc2d_library(replay SOURCES ${RC2D_REPLAY_SOURCES} PUBLIC_LINK ${RC2D_REPLAY_LINK})
