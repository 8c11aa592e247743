# SPDX-License-Identifier: MIT
# Learning: episode simulator, situation sets, evaluation harness, trainers. The MPI episode
# pool (mpi_pool.cpp) is compiled only when MPI was found and RC2D_WITH_MPI is on.
file(GLOB RC2D_LEARNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER RC2D_LEARNING_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
if(RC2D_HAVE_MPI)
  list(APPEND RC2D_LEARNING_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_pool.cpp)
endif()
rc2d_library(learning SOURCES ${RC2D_LEARNING_SOURCES}
             PUBLIC_LINK rc2d::skills rc2d::physics nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
                         Threads::Threads)
if(TARGET rc2d::valuefn)
  target_link_libraries(rc2d_learning PUBLIC rc2d::valuefn)
endif()
if(RC2D_HAVE_MPI)
  target_link_libraries(rc2d_learning PUBLIC MPI::MPI_CXX)
  target_compile_definitions(rc2d_learning PUBLIC RC2D_WITH_MPI=1)
endif()
