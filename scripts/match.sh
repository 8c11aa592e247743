#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Plays one match against a real rcssserver 19 and prints the score (and, with python3, the
# match statistics of scripts/match_stats.py).
#
#   scripts/match.sh [-s] [-p PORT] [-o DIR] [-l LEFT_START] [-r RIGHT_START]
#                    [-L LEFT_NAME] [-R RIGHT_NAME] [-H HALF_TIME_S] [-x] [-- server options]
#
#   -s            synch mode (server::synch_mode=1: as fast as the players think); default real time
#   -p PORT       player port (coach PORT+1, online coach PORT+2); default 6300
#   -o DIR        where the rcg/rcl logs, team logs and stats go; default match-logs/<date>
#   -l / -r FILE  a team's start script, called helios-style: FILE -h HOST -p PORT -t NAME
#                 (default: scripts/start_team.sh, i.e. rc2d, for both sides)
#   -L / -R NAME  team names (default rc2d and rc2d_b; two teams need different names)
#   -H SECONDS    half_time (default 300 = 3000 cycles, a full 6000-cycle match)
#   -x            allow extra time and penalties (default off: the match ends at 2 halves)
# The server comes from $RCSSSERVER or PATH. It runs in auto mode: kick-off once both teams
# are connected, exit after the match; the teams are then given 15 s to exit on their own
# before the script stops them (and says so).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
synch=0
port=6300
out=""
left="$here/start_team.sh"
right="$here/start_team.sh"
lname="rc2d"
rname="rc2d_b"
half=300
extra=0
while getopts "sp:o:l:r:L:R:H:x" opt; do
  case "$opt" in
    s) synch=1 ;;
    p) port="$OPTARG" ;;
    o) out="$OPTARG" ;;
    l) left="$OPTARG" ;;
    r) right="$OPTARG" ;;
    L) lname="$OPTARG" ;;
    R) rname="$OPTARG" ;;
    H) half="$OPTARG" ;;
    x) extra=1 ;;
    *) sed -n '2,22p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))

. "$(dirname "$0")/lib/find_rcssserver.sh"
server=$RCSSSERVER_BIN
[[ "$lname" == "$rname" ]] && { echo "match.sh: the two teams need different names" >&2; exit 2; }
for s in "$left" "$right"; do
  [[ -x "$s" ]] || { echo "match.sh: team start script '$s' is not executable" >&2; exit 2; }
done
[[ -n "$out" ]] || out="match-logs/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

conf="$(mktemp -d)"
pids=()
cleanup() {
  # Only what this script started: the team process groups and the server.
  for g in "${pids[@]}"; do kill -TERM -- "-$g" 2>/dev/null || true; done
  [[ -n "${spid:-}" ]] && kill -TERM "$spid" 2>/dev/null || true
  rm -rf "$conf"
}
trap cleanup EXIT INT TERM

extra_opts=(server::nr_extra_halfs=0 server::penalty_shoot_outs=0)
[[ $extra == 1 ]] && extra_opts=()

RCSS_CONF_DIR="$conf" "$server" \
  server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::synch_mode="$synch" server::auto_mode=1 server::kick_off_wait=50 \
  server::game_over_wait=20 server::connect_wait=600 server::half_time="$half" \
  server::game_log_dir="$out" server::text_log_dir="$out" \
  server::game_log_compression=0 server::text_log_compression=0 \
  server::game_log_fixed=1 server::game_log_fixed_name=match \
  server::text_log_fixed=1 server::text_log_fixed_name=match \
  server::game_log_dated=0 server::text_log_dated=0 server::keepaway_logging=0 \
  "${extra_opts[@]}" "$@" > "$out/server.log" 2>&1 &
spid=$!
sleep 1
kill -0 "$spid" 2>/dev/null || { echo "match.sh: the server did not start (see $out/server.log)" >&2; exit 1; }

start_team() {  # script name side
  # setsid: each team in its own process group, so exactly its processes can be stopped.
  local extra=()
  # rc2d's own start script also writes one log file per player and the decision statistics.
  [[ "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" == "$here/start_team.sh" ]] &&
    extra=(-l "$out/$3" -- --team-stats "$out/stats")
  setsid "$1" -h 127.0.0.1 -p "$port" -t "$2" "${extra[@]}" > "$out/$3.log" 2>&1 &
  pids+=($!)
}
mkdir -p "$out/left" "$out/right"
start_team "$left" "$lname" left
sleep 2
start_team "$right" "$rname" right

t0=$(date +%s)
wait "$spid" || true
spid=""
t1=$(date +%s)

# Clean exit: the players must leave by themselves once the server has stopped.
unclean=0
for i in $(seq 1 15); do
  alive=0
  for g in "${pids[@]}"; do pgrep -g "$g" > /dev/null 2>&1 && alive=1; done
  [[ $alive == 0 ]] && break
  sleep 1
done
for g in "${pids[@]}"; do
  if pgrep -g "$g" > /dev/null 2>&1; then
    unclean=$((unclean + $(pgrep -g "$g" | wc -l)))
    kill -TERM -- "-$g" 2>/dev/null || true
  fi
done
pids=()
echo "server ran $((t1 - t0)) s; processes still running 15 s after the server stopped: $unclean"

rcg="$out/match.rcg"
if [[ ! -f "$rcg" ]]; then
  echo "match.sh: no game log in $out" >&2
  exit 1
fi
# The last (team TIME LEFT RIGHT SCORE_L SCORE_R ...) line of the game log has the score.
grep '^(team ' "$rcg" | tail -1 | awk '{ printf "Score: %s %s - %s %s\n", $3, $5, $6, $4 }' \
  | tr -d ')'
if command -v python3 > /dev/null; then
  python3 "$here/match_stats.py" "$out" || true
fi
echo "logs: $out"
