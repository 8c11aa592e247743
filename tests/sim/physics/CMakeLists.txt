# SPDX-License-Identifier: MIT
rc2d_test(test_physics_unit LABEL unit SOURCES physics_unit_test.cpp LIBS rc2d::physics)
rc2d_test(test_physics_golden LABEL golden SOURCES golden_test.cpp noisy_ks_test.cpp
          LIBS rc2d::physics rc2d::trace)
rc2d_test(test_physics_determinism LABEL determinism SOURCES determinism_test.cpp
          LIBS rc2d::physics)
