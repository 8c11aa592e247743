# SPDX-License-Identifier: MIT
# rc2d::result: the one error vocabulary (Error, Result<T>, Status; header only); a leaf of the
# layer graph that every layer reaches (through sim/sexp, or directly: valuefn, net/udp's users).
rc2d_library(result)
