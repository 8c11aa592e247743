# SPDX-License-Identifier: MIT
rc2d_test(test_check LABEL unit SOURCES assert_test.cpp LIBS rc2d::check)
