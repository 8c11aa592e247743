# SPDX-License-Identifier: MIT
# The command line as a user meets it: each test runs the built rc2d binary on bad input and
# checks the exit status and the message (label cli, part of the default test run).
if(TARGET rc2d)
  file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  rc2d_test(test_cli LABEL cli SOURCES ${CLI_SOURCES} run_rc2d.cpp)
  add_dependencies(test_cli rc2d)
  target_compile_definitions(test_cli PRIVATE RC2D_EXE="$<TARGET_FILE:rc2d>")
endif()
# With MPI, `rc2d learn --mpi` is run under the mpirun FindMPI found (cli_learn_mpi_test.cpp).
if(TARGET test_cli AND RC2D_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_cli PRIVATE RC2D_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
