#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Starts a team of 11 rc2d players against a running rcssserver: number 1 connects as the
# goalie, then 2..11 in order (the server gives uniform numbers in connection order); then the
# online coach (rc2d coach on the online coach port, PORT+2 unless -P), which gives the roles
# their heterogeneous types before kick-off.
# Usage: scripts/start_team.sh [-h HOST] [-p PORT] [-P COACH_PORT] [-C] [-t TEAM] [-l LOGDIR]
#                              [-r RECDIR] [-- extra rc2d play flags, e.g. --intercept mb]
# Runs build/bin/rc2d or $RC2D_BIN. Waits for all players, then stops the coach; Ctrl-C stops
# them all (each sends bye). -C: no coach (the server then assigns the types at kick-off).
# -l LOGDIR: one log per player (TEAM-N.log) and TEAM-coach.log.
# -r RECDIR makes every player record its datagrams to RECDIR/TEAM-N.rec (rc2d play --record).
set -euo pipefail
HOST=127.0.0.1
PORT=6000
TEAM=rc2d
LOGDIR=
RECDIR=
COACH_PORT=
COACH=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h) HOST=$2; shift 2 ;;
    -p) PORT=$2; shift 2 ;;
    -P) COACH_PORT=$2; shift 2 ;;
    -C) COACH=0; shift ;;
    -t) TEAM=$2; shift 2 ;;
    -l) LOGDIR=$2; shift 2 ;;
    -r) RECDIR=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "usage: $0 [-h HOST] [-p PORT] [-P COACH_PORT] [-C] [-t TEAM] [-l LOGDIR] [-r RECDIR] [-- rc2d play flags]" >&2; exit 2 ;;
  esac
done
HERE=$(cd "$(dirname "$0")/.." && pwd)
BIN=${RC2D_BIN:-$HERE/build/bin/rc2d}
if [ ! -x "$BIN" ]; then echo "no rc2d binary at $BIN (build first or set RC2D_BIN)" >&2; exit 2; fi
[ -n "$LOGDIR" ] && mkdir -p "$LOGDIR"
[ -n "$RECDIR" ] && mkdir -p "$RECDIR"

[ -z "$COACH_PORT" ] && COACH_PORT=$((PORT + 2))

PIDS=()
COACH_PID=
stop() {
  for p in "${PIDS[@]}" $COACH_PID; do kill -TERM "$p" 2>/dev/null || true; done
}
trap stop INT TERM

for n in $(seq 1 11); do
  FLAGS=(-h "$HOST" -p "$PORT" -t "$TEAM" -n "$n")
  [ "$n" -eq 1 ] && FLAGS+=(-g)
  [ -n "$LOGDIR" ] && FLAGS+=(--log-file "$LOGDIR/$TEAM-$n.log")
  [ -n "$RECDIR" ] && FLAGS+=(--record "$RECDIR/$TEAM-$n.rec")
  "$BIN" play "${FLAGS[@]}" "$@" &
  PIDS+=($!)
  sleep 0.1  # keep the connection order, so uniform number = formation number
done
if [ "$COACH" -eq 1 ]; then
  sleep 0.3  # the players' inits first: a substitution needs the player on the field
  CFLAGS=(-h "$HOST" -p "$COACH_PORT" -t "$TEAM")
  [ -n "$LOGDIR" ] && CFLAGS+=(--log-file "$LOGDIR/$TEAM-coach.log")
  "$BIN" coach "${CFLAGS[@]}" &
  COACH_PID=$!
fi
STATUS=0
for p in "${PIDS[@]}"; do wait "$p" || STATUS=$?; done
# The players are gone: so is the coach (it ends by itself at time over; this covers the rest).
if [ -n "$COACH_PID" ]; then
  kill -TERM "$COACH_PID" 2>/dev/null || true
  wait "$COACH_PID" || true
fi
exit $STATUS
