#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Plays a series of full matches of rc2d against another team on a real rcssserver 19, sides
# alternating, and prints per match and in total what scripts/series_stats.py measures (score,
# shots, passes, tackles, fouls, offside, possession, territory, set plays, stamina at half
# time, and how every goal against came about). docs/benchmarks.md ("Team") defines the counts.
#
#   scripts/series.sh -n N -r OPPONENT_START_SH [-s synch|realtime] [-o DIR] [-p PORT]
#                     [-l OUR_START_SH] [-R NAME] [-H HALF_TIME_S] [-T TIMEOUT_S]
#                     [-- server options]
#
#   -n N          number of matches (rc2d is the left team in matches 1, 3, ...)
#   -r FILE       the opponent's start script, called helios-style from its own directory:
#                 FILE -h HOST -p PORT -t NAME
#   -s MODE       synch (default: as fast as the players think) or realtime
#   -o DIR        output directory (default series-logs/<date>); match k goes to DIR/mK/,
#                 the summary to DIR/series.json and DIR/series.txt
#   -p PORT       player port (coach PORT+1, online coach PORT+2); default 17300
#   -l FILE       our start script (default scripts/start_team.sh)
#   -R NAME       the opponent's team name (default: from its directory, e.g. helios-base)
#   -H SECONDS    half_time (default 300 = a full 6000-cycle match)
#   -T SECONDS    wall-clock limit per match, after which it is stopped (default 1800)
#   -e "FLAGS"    extra flags for our players (passed to OUR_START_SH after --, e.g.
#                 "--log-level debug")
# `scripts/series_stats.py table DIR` prints DIR/series.json as the Markdown table of
# docs/benchmarks.md. No extra time and no penalty shoot-out. The server comes from $RCSSSERVER or PATH. Every
# process the script starts (server and both teams, each in its own process group) is stopped
# when a match ends, on Ctrl-C and on any exit.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
n=""
opp=""
mode=synch
out=""
port=17300
ours="$here/start_team.sh"
oname=""
half=300
limit=1800
extra=""
usage() { sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while getopts "n:r:s:o:p:l:R:H:T:e:h" opt; do
  case "$opt" in
    n) n="$OPTARG" ;;
    r) opp="$OPTARG" ;;
    s) mode="$OPTARG" ;;
    o) out="$OPTARG" ;;
    p) port="$OPTARG" ;;
    l) ours="$OPTARG" ;;
    R) oname="$OPTARG" ;;
    H) half="$OPTARG" ;;
    T) limit="$OPTARG" ;;
    e) extra="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ -n "$n" && -n "$opp" ]] || usage
[[ "$n" =~ ^[0-9]+$ && "$n" -ge 1 ]] || { echo "series.sh: -n needs a positive number" >&2; exit 2; }
case "$mode" in synch) synch=1 ;; realtime) synch=0 ;; *) echo "series.sh: -s synch|realtime" >&2; exit 2 ;; esac
for s in "$opp" "$ours"; do
  [[ -x "$s" ]] || { echo "series.sh: start script '$s' is not executable" >&2; exit 2; }
done
opp="$(cd "$(dirname "$opp")" && pwd)/$(basename "$opp")"
ours="$(cd "$(dirname "$ours")" && pwd)/$(basename "$ours")"
command -v python3 > /dev/null || { echo "series.sh: needs python3 for the statistics" >&2; exit 2; }

. "$here/lib/find_rcssserver.sh"
server=$RCSSSERVER_BIN

our_name=rc2d
if [[ -z "$oname" ]]; then
  oname="$(basename "$(dirname "$opp")")"
  [[ "$oname" == bin ]] && oname="$(basename "$(dirname "$(dirname "$opp")")")"
fi
oname="$(printf '%s' "$oname" | tr -c 'A-Za-z0-9_+-' '_' | cut -c1-15)"
[[ "$oname" == "$our_name" || -z "$oname" ]] && oname=opponent

[[ -n "$out" ]] || out="series-logs/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
conf="$(mktemp -d)"

groups=()  # process group ids of everything started for the current match
stop_groups() {
  local g
  for g in "${groups[@]}"; do kill -TERM -- "-$g" 2>/dev/null || true; done
  local i alive
  for i in 1 2 3 4 5; do
    alive=0
    for g in "${groups[@]}"; do kill -0 -- "-$g" 2>/dev/null && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 1
  done
  for g in "${groups[@]}"; do kill -KILL -- "-$g" 2>/dev/null || true; done
  groups=()
}
on_exit() { stop_groups; rm -rf "$conf"; }
on_signal() { echo "series.sh: interrupted; stopping everything it started" >&2; exit 130; }
trap on_exit EXIT
trap on_signal INT TERM

# start_group LOG DIR CMD...: runs CMD in DIR in a new session (its own process group, so
# exactly its processes can be stopped later) and records the group id.
start_group() {
  local log="$1" dir="$2"
  shift 2
  (cd "$dir" && exec setsid "$@") > "$log" 2>&1 &
  # setsid execs in place (the subshell is not a group leader), so $! is the group id.
  groups+=($!)
}

play_match() {  # index
  local k="$1" m="$out/m$1"
  shift
  rm -rf "$m"
  mkdir -p "$m/ours" "$m/stats"
  local lname rname lstart rstart
  if (( k % 2 == 1 )); then
    lname=$our_name; rname=$oname
  else
    lname=$oname; rname=$our_name
  fi
  start_group "$m/server.log" "$m" env RCSS_CONF_DIR="$conf" "$server" \
    server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
    server::synch_mode="$synch" server::auto_mode=1 server::kick_off_wait=50 \
    server::game_over_wait=20 server::connect_wait=600 server::half_time="$half" \
    server::nr_extra_halfs=0 server::penalty_shoot_outs=0 \
    server::game_log_dir="$m" server::text_log_dir="$m" \
    server::game_log_compression=0 server::text_log_compression=0 \
    server::game_log_fixed=1 server::game_log_fixed_name=match \
    server::text_log_fixed=1 server::text_log_fixed_name=match \
    server::game_log_dated=0 server::text_log_dated=0 server::keepaway_logging=0 "$@"
  local spid=${groups[0]}
  sleep 1
  kill -0 "$spid" 2>/dev/null || { echo "series.sh: the server did not start (see $m/server.log)" >&2; return 1; }
  local first second
  if [[ $lname == "$our_name" ]]; then
    start_group "$m/ours.log" "$m" env RC2D_TEAM_STATS="$m/stats" "$ours" -h 127.0.0.1 -p "$port" -t "$our_name" -l "$m/ours" ${extra:+-- $extra}
    sleep 2
    start_group "$m/opponent.log" "$(dirname "$opp")" "$opp" -h 127.0.0.1 -p "$port" -t "$oname"
  else
    start_group "$m/opponent.log" "$(dirname "$opp")" "$opp" -h 127.0.0.1 -p "$port" -t "$oname"
    sleep 2
    start_group "$m/ours.log" "$m" env RC2D_TEAM_STATS="$m/stats" "$ours" -h 127.0.0.1 -p "$port" -t "$our_name" -l "$m/ours" ${extra:+-- $extra}
  fi
  local t0=$SECONDS timed_out=0
  while kill -0 "$spid" 2>/dev/null; do
    if (( SECONDS - t0 > limit )); then timed_out=1; break; fi
    sleep 1
  done
  # The players leave by themselves once the server has gone; give them a few seconds.
  local i g alive
  for i in $(seq 1 10); do
    alive=0
    for g in "${groups[@]:1}"; do kill -0 -- "-$g" 2>/dev/null && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 1
  done
  stop_groups
  echo "{\"wall_s\": $((SECONDS - t0)), \"timed_out\": $timed_out, \"our_name\": \"$our_name\", \"opponent\": \"$oname\", \"mode\": \"$mode\"}" > "$m/run.json"
}

: > "$out/series.txt"
for k in $(seq 1 "$n"); do
  echo "== match $k of $n: $( ((k % 2 == 1)) && echo "$our_name (left) vs $oname" || echo "$oname vs $our_name (right)") ==" | tee -a "$out/series.txt"
  play_match "$k" "$@" || { echo "match $k failed to start; stopping the series" | tee -a "$out/series.txt"; exit 1; }
  python3 "$here/series_stats.py" match "$out/m$k" --us "$our_name" | tee -a "$out/series.txt" || true
done
python3 "$here/series_stats.py" total "$out" --us "$our_name" | tee -a "$out/series.txt"
echo "logs and summaries: $out (series.json, series.txt, mK/)"
