# SPDX-License-Identifier: MIT
rc2d_test(test_result LABEL unit SOURCES result_test.cpp LIBS rc2d::result)
