#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Build if needed, then run every test except those labelled slow. Extra arguments go to ctest
# (e.g. ./scripts/test.sh -L golden).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
cd build
ctest --output-on-failure --label-exclude slow -j "${JOBS:-$(nproc)}" "$@"
