#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configure (once) and build the release preset into build/. JOBS overrides the parallelism.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset release
fi
cmake --build build -j "$JOBS"
