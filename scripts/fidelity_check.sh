#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Captures fresh random noise-free traces from a real rcssserver with scripts/capture_random.py
# (one trace per scenario class) into a temp dir and runs `rc2d simcheck` on each.
#
# Usage: scripts/fidelity_check.sh SEED [capture_random.py options, e.g. --cases 20 --only kick]
# Env:   RCSSSERVER (else rcssserver on PATH), RC2D (default build/bin/rc2d),
#        FIDELITY_PORT (server port, default 17100; uses PORT..PORT+2),
#        KEEP=1 keeps the traces (they are also kept when a check fails).
# Exit:  0 every trace passes, 1 some quantity is out of tolerance, 2 a trace is unreadable or
#        the capture failed, 77 no rcssserver (a test can treat that as skipped).
set -uo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 1 ] || ! [[ $1 =~ ^[0-9]+$ ]]; then
  echo "usage: $(basename "$0") SEED [capture_random.py options]" >&2
  exit 2
fi
SEED=$1
shift
RC2D=${RC2D:-$HERE/build/bin/rc2d}
if [ ! -x "$RC2D" ]; then
  echo "$(basename "$0"): no $RC2D (build first: scripts/build.sh)" >&2
  exit 2
fi
SERVER=${RCSSSERVER:-$(command -v rcssserver || true)}
if [ -z "$SERVER" ] || [ ! -x "$SERVER" ]; then
  echo "$(basename "$0"): SKIPPED: no rcssserver (set RCSSSERVER or put it on PATH)" >&2
  exit 77
fi

OUT=$(mktemp -d "${TMPDIR:-/tmp}/fidelity_${SEED}_XXXXXX")
python3 "$HERE/scripts/capture_random.py" --server "$SERVER" --seed "$SEED" \
  --port "${FIDELITY_PORT:-17100}" --out "$OUT" "$@"
cap=$?
if [ $cap -ne 0 ]; then
  echo "$(basename "$0"): capture failed (status $cap); partial traces in $OUT" >&2
  exit 2
fi

status=0
summary=()
for trace in "$OUT"/*.jsonl; do
  cls=$(basename "$trace" .jsonl)
  report=$("$RC2D" simcheck --trace "$trace")
  rc=$?
  echo "$report"
  if [ $rc -eq 0 ]; then
    summary+=("$(printf '%-15s PASS' "$cls")")
  else
    fails=$(echo "$report" | awk '$NF == "FAIL" && NF >= 6 { printf "%s%s %.3gx tol (line %s)", sep, $1, $(NF-2), $(NF-1); sep = "; " }')
    summary+=("$(printf '%-15s FAIL %s' "$cls" "${fails:-unreadable}")")
    [ $rc -gt $status ] && status=$rc
  fi
done

echo "fidelity_check seed $SEED:"
printf '  %s\n' "${summary[@]}"
if [ $status -ne 0 ] || [ "${KEEP:-0}" = 1 ]; then
  echo "traces kept in $OUT"
else
  rm -rf "$OUT"
fi
exit $status
