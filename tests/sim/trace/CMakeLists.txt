# SPDX-License-Identifier: MIT
rc2d_test(test_trace LABEL unit SOURCES trace_test.cpp LIBS rc2d::trace)
