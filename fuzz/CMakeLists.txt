# SPDX-License-Identifier: MIT
# libFuzzer targets (configure with -DRC2D_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RC2D_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(RC2D_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
# The code under test gets coverage instrumentation and the sanitizers; only the fuzz
# executable links libFuzzer's main.
foreach(lib rc2d_protocol rc2d_params)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${RC2D_FUZZ_FLAGS})
endforeach()
add_executable(fuzz_protocol protocol_fuzzer.cpp)
target_link_libraries(fuzz_protocol PRIVATE rc2d::protocol)
target_compile_options(fuzz_protocol PRIVATE -fsanitize=fuzzer ${RC2D_FUZZ_FLAGS})
target_link_options(fuzz_protocol PRIVATE -fsanitize=fuzzer ${RC2D_FUZZ_FLAGS})
