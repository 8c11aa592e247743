#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job on the embedded default (the in-process simulator, no rcssserver): the intercept
# table of every policy on the canonical situation set (issue 4, docs/benchmarks.md
# "Intercept"), noise-free, classic and modern action set; then the physics fidelity report
# over the bundled real-server traces (issue 2).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin/rc2d
SET=config/benchmark/intercept_1000.jsonl
for actions in classic modern; do
  echo "== rc2d eval --situations $SET --policy all --action-set $actions"
  "$BIN" eval --situations "$SET" --policy all --action-set "$actions"
done
echo "(the modern table's learnt* and auto* rows use models/learnt_intercept_modern.rc2dv, the"
echo " paper-style 6-24-1 MLP of the first session, an older and much weaker model than the"
echo " policy-iteration model of the classic table; docs/results.md \"Learning\")"
for trace in tests/data/physics/noisefree.jsonl tests/data/physics/goalie_catch.jsonl; do
  echo "== rc2d simcheck --trace $trace"
  "$BIN" simcheck --trace "$trace"
done
