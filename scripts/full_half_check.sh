#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The full-half check of issue 3: a real rcssserver 19 on loopback, one or two teams of 11
# `rc2d play` processes (number 1 the goalie), one half of 3000 cycles (the game is cut to one
# half: nr_normal_halfs=1, no extra time, auto kick-off). Afterwards every player's summary
# line is collected: (error ...) replies, warnings, unparsable messages, commands missing from
# sense_body's counters, late decisions (real-time: > 80 ms after sense_body).
# Usage: scripts/full_half_check.sh [--synch] [--teams 1|2] [--port P] [--out DIR]
# Needs rcssserver on PATH (or RCSSSERVER=/path/to/rcssserver) and build/bin/rc2d (or $RC2D_BIN).
set -euo pipefail
SYNCH=false
TEAMS=1
PORT=6210
OUT=
while [ $# -gt 0 ]; do
  case "$1" in
    --synch) SYNCH=true; shift ;;
    --teams) TEAMS=$2; shift 2 ;;
    --port) PORT=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "usage: $0 [--synch] [--teams 1|2] [--port P] [--out DIR]" >&2; exit 2 ;;
  esac
done
HERE=$(cd "$(dirname "$0")/.." && pwd)
. "$HERE/scripts/lib/find_rcssserver.sh"
SERVER=$RCSSSERVER_BIN
export RC2D_BIN=${RC2D_BIN:-$HERE/build/bin/rc2d}
OUT=${OUT:-$(mktemp -d /tmp/rc2d-half-XXXX)}
mkdir -p "$OUT"
CONF=$(mktemp -d)
RCSS_CONF_DIR=$CONF "$SERVER" server::port=$PORT server::coach_port=$((PORT + 1)) \
  server::olcoach_port=$((PORT + 2)) server::synch_mode=$SYNCH server::auto_mode=true \
  server::connect_wait=100 server::kick_off_wait=20 server::game_over_wait=20 \
  server::nr_normal_halfs=1 server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
  server::game_logging=true server::text_logging=true server::game_log_dir="$OUT" \
  server::text_log_dir="$OUT" server::keepaway_log_dir="$OUT" server::keepaway_logging=false \
  > "$OUT/server.log" 2>&1 &
SERVER_PID=$!
trap 'kill $SERVER_PID 2>/dev/null || true' EXIT
sleep 1
START=$(date +%s)
"$HERE/scripts/start_team.sh" -p "$PORT" -t rc2dA -l "$OUT" &
TEAM_A=$!
TEAM_B=
if [ "$TEAMS" = 2 ]; then
  sleep 1.5
  "$HERE/scripts/start_team.sh" -p "$PORT" -t rc2dB -l "$OUT" &
  TEAM_B=$!
fi
STATUS=0
wait $TEAM_A || STATUS=$?
[ -n "$TEAM_B" ] && { wait $TEAM_B || STATUS=$?; }
END=$(date +%s)
wait $SERVER_PID 2>/dev/null || true
trap - EXIT

echo "logs in $OUT; players exit status $STATUS; wall time $((END - START)) s"
grep -h "summary" "$OUT"/*.log | sed 's/.*summary/summary/' | sort | uniq -c | sed 's/^/  /' | head -30
python3 - "$OUT" <<'PY'
import glob, re, sys
keys = ["last_time", "cycles", "server_errors", "server_warnings", "parse_failures",
        "missed_commands", "late_decisions", "skipped_cycles", "foreign_datagrams"]
tot = {k: 0 for k in keys}
n = 0
min_time = None
for f in sorted(glob.glob(sys.argv[1] + "/rc2d*.log")):
    for line in open(f):
        if "summary" not in line:
            continue
        n += 1
        for k in keys:
            m = re.search(r"\b%s (\d+)" % k, line)
            v = int(m.group(1)) if m else 0
            if k == "last_time":
                min_time = v if min_time is None else min(min_time, v)
            else:
                tot[k] += v
print("players with a summary: %d" % n)
print("lowest last_time: %s" % min_time)
for k in keys[1:]:
    print("total %s: %d" % (k, tot[k]))
PY
score=$(grep -h "Score" "$OUT/server.log" | tail -1 || true)
echo "server: ${score:-no score line}"
exit $STATUS
