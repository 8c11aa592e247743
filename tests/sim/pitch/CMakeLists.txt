# SPDX-License-Identifier: MIT
rc2d_test(test_pitch LABEL unit SOURCES landmarks_test.cpp LIBS rc2d::pitch)
