# SPDX-License-Identifier: MIT
# Google Benchmark programs: bench/<name>_bench.cpp -> build/bin/bench_<name>. Figures and the
# commands that produced them go to docs/benchmarks.md.
file(GLOB RC2D_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${RC2D_BENCH_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stem ${stem})
  add_executable(bench_${stem} ${src})
  target_link_libraries(bench_${stem} PRIVATE rc2d::agent benchmark::benchmark rc2d::warnings)
  target_compile_definitions(bench_${stem} PRIVATE RC2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
