# SPDX-License-Identifier: MIT
# rc2d::sexp: the one reader of s-expression text (header only); a leaf of the layer graph.
rc2d_library(sexp PUBLIC_LINK rc2d::result)
