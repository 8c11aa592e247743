# SPDX-License-Identifier: MIT
# rc2d::geom: header-only 2-D vectors and angles; the leaf of the layer graph.
rc2d_library(geom)
