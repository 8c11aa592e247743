# SPDX-License-Identifier: MIT
rc2d_test(test_physics_unit LABEL unit SOURCES physics_unit_test.cpp play_mode_test.cpp model_test.cpp
          command_parser_test.cpp solo_step_test.cpp
          LIBS rc2d::physics)
rc2d_test(test_physics_golden LABEL golden SOURCES golden_test.cpp noisy_ks_test.cpp
          LIBS rc2d::physics rc2d::trace)
rc2d_test(test_physics_golden_classes LABEL golden SOURCES golden_classes_test.cpp
          LIBS rc2d::physics rc2d::trace)
# The same check on a trace captured now from a real rcssserver 19 (scripts/fidelity_check.sh
# on a fresh seed); skipped (exit 77) without a server. About 50 s (more with FIDELITY_CASES), so not in the
# default ./scripts/test.sh run: ctest -L golden_server.
add_test(NAME fidelity_check_fresh_seed
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/fidelity_check_fresh.sh)
set_tests_properties(fidelity_check_fresh_seed PROPERTIES
  LABELS "golden_server;slow" SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "RC2D=${CMAKE_BINARY_DIR}/bin/rc2d")
rc2d_test(test_physics_determinism LABEL determinism SOURCES determinism_test.cpp
          LIBS rc2d::physics)
