#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# World-model accuracy recording (issue 3, item 5): for each view width, a real rcssserver 19
# in synch mode with server::fullstate_l=true runs CYCLES cycles of rc2dA (left, every player
# recording with --record and keeping that view width) against rc2dB (right, auto view).
# Then `rc2d wm-accuracy` replays the left team's recordings and prints the error
# distribution of self position, body direction, ball position and velocity vs fullstate.
# Usage: scripts/record_accuracy.sh [--cycles N] [--port P] [--out DIR] [--views "narrow normal wide"]
set -euo pipefail
CYCLES=1000
PORT=6240
OUT=
VIEWS="narrow normal wide"
while [ $# -gt 0 ]; do
  case "$1" in
    --cycles) CYCLES=$2; shift 2 ;;
    --port) PORT=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --views) VIEWS=$2; shift 2 ;;
    *) echo "usage: $0 [--cycles N] [--port P] [--out DIR] [--views LIST]" >&2; exit 2 ;;
  esac
done
HERE=$(cd "$(dirname "$0")/.." && pwd)
. "$HERE/scripts/lib/find_rcssserver.sh"
SERVER=$RCSSSERVER_BIN
export RC2D_BIN=${RC2D_BIN:-$HERE/build/bin/rc2d}
OUT=${OUT:-$(mktemp -d /tmp/rc2d-acc-XXXX)}
for VIEW in $VIEWS; do
  D="$OUT/$VIEW"
  mkdir -p "$D"
  CONF=$(mktemp -d)
  # half_time is in units of 10 cycles.
  RCSS_CONF_DIR=$CONF "$SERVER" server::port=$PORT server::coach_port=$((PORT + 1)) \
    server::olcoach_port=$((PORT + 2)) server::synch_mode=true server::fullstate_l=true \
    server::auto_mode=true server::connect_wait=100 server::kick_off_wait=20 \
    server::game_over_wait=20 server::half_time=$((CYCLES / 10)) server::nr_normal_halfs=1 \
    server::nr_extra_halfs=0 server::penalty_shoot_outs=false server::game_logging=false \
    server::text_logging=false server::keepaway_logging=false server::game_log_dir="$D" \
    server::text_log_dir="$D" server::keepaway_log_dir="$D" > "$D/server.log" 2>&1 &
  SERVER_PID=$!
  sleep 1
  # --ignore-fullstate: the fullstate is the ground truth here, the belief must come from vision.
  "$HERE/scripts/start_team.sh" -p "$PORT" -t rc2dA -l "$D" -r "$D" -- --view "$VIEW" --ignore-fullstate &
  A=$!
  sleep 1.5
  "$HERE/scripts/start_team.sh" -p "$PORT" -t rc2dB -l "$D" &
  B=$!
  wait $A || true
  wait $B || true
  wait $SERVER_PID 2>/dev/null || true
  echo "== $VIEW ($D)"
  "$RC2D_BIN" wm-accuracy "$D"/rc2dA-*.rec
done
