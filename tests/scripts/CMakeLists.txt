# SPDX-License-Identifier: MIT
# scripts/table1.sh --quick end to end (every Table 1 row trained to two tiny columns, evaluated
# on 20 canonical situations, the table and the plot written): about a minute on two cores.
add_test(NAME table1_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/table1_quick_check.sh ${CMAKE_BINARY_DIR}/table1_quick)
set_tests_properties(table1_quick PROPERTIES LABELS "scripts" TIMEOUT 300
  ENVIRONMENT "RC2D=${CMAKE_BINARY_DIR}/bin/rc2d")
