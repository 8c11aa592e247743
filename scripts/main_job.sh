#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job on the embedded default: for now the physics fidelity report over the bundled
# real-server traces (issue 2); the intercept table of every policy replaces it (issue 4).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin/rc2d
for trace in tests/data/physics/noisefree.jsonl tests/data/physics/goalie_catch.jsonl; do
  echo "== rc2d simcheck --trace $trace"
  "$BIN" simcheck --trace "$trace"
done
