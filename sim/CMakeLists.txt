# SPDX-License-Identifier: MIT
# The pure simulator, below every other layer: geometry, the invariant check, the s-expression
# reader, parameters, the forward model, the pitch table, and the real-server trace reader.
# Nothing here includes net/ or the belief.
add_subdirectory(geom)
add_subdirectory(result)
add_subdirectory(check)
add_subdirectory(sexp)
add_subdirectory(params)
add_subdirectory(physics)
add_subdirectory(pitch)
add_subdirectory(trace)
