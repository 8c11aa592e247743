# SPDX-License-Identifier: MIT
# rc2d::pitch: where the flags, goals and lines are (pure data, no protocol).
rc2d_library(pitch SOURCES landmarks.cpp PUBLIC_LINK rc2d::geom)
