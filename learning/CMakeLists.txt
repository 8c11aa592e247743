# SPDX-License-Identifier: MIT
# Learning: episode simulator, situation sets, evaluation harness, trainers.
file(GLOB RC2D_LEARNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(learning SOURCES ${RC2D_LEARNING_SOURCES}
             PUBLIC_LINK rc2d::skills rc2d::physics nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
                         Threads::Threads)
if(TARGET rc2d::valuefn)
  target_link_libraries(rc2d_learning PUBLIC rc2d::valuefn)
endif()
