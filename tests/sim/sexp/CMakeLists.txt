# SPDX-License-Identifier: MIT
rc2d_test(test_sexp LABEL unit SOURCES cursor_test.cpp LIBS rc2d::sexp)
