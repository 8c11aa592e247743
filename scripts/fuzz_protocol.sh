#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer target for net/protocol with clang (address + undefined sanitizers) and
# runs it for a bounded time with the real rcssserver transcripts and the past findings in
# fuzz/corpus/ as seed corpus.
# Usage: scripts/fuzz_protocol.sh [SECONDS=60] [BUILD_DIR=build-fuzz]
# Prints libFuzzer's final stats (executions) and the number of crashes found; crash inputs
# are kept in BUILD_DIR/fuzz-artifacts/. Exit status 1 if any crash was found.
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${2:-${root}/build-fuzz}"
jobs="${FUZZ_BUILD_JOBS:-2}"

if [[ ! -x "${build}/bin/fuzz_protocol" ]]; then
  cmake -S "${root}" -B "${build}" -DRC2D_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_BUILD_TYPE=Release -DRC2D_BUILD_TESTS=OFF -DRC2D_BUILD_BENCHMARKS=OFF >/dev/null
fi
if ! cmake --build "${build}" -j"${jobs}" --target fuzz_protocol >"${build}/fuzz-build.log" 2>&1; then
  cat "${build}/fuzz-build.log" >&2
  exit 2
fi

corpus="${build}/fuzz-corpus"
artifacts="${build}/fuzz-artifacts"
rm -rf "${corpus}"
mkdir -p "${corpus}" "${artifacts}"
# One seed per received datagram (unique lines) and per sent command text.
python3 - "${root}/tests/data" "${corpus}" <<'PY'
import hashlib, json, pathlib, sys
data, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
seeds = set()
for f in list((data / "stream").glob("*_recv.txt")) + list((data / "handshake").glob("*.txt")):
    seeds.update(l for l in f.read_text(errors="replace").splitlines())
for f in (data / "stream").glob("*_sent.jsonl"):
    seeds.update(json.loads(l)["text"] for l in f.read_text().splitlines() if l)
for f in (data / "physics").glob("goalie_catch.jsonl"):
    for l in f.read_text().splitlines():
        seeds.add(json.loads(l)["fullstate_after"])
for s in seeds:
    b = s.encode()
    (out / hashlib.sha1(b).hexdigest()).write_bytes(b)
print(f"seed corpus: {len(seeds)} inputs", file=sys.stderr)
PY
# Past findings (fuzz/corpus/), also replayed by the unit test Commands.EveryFuzzCorpusFileRoundTrips.
cp "${root}"/fuzz/corpus/* "${corpus}/"

log="${build}/fuzz-last.log"
set +e
"${build}/bin/fuzz_protocol" "${corpus}" -max_total_time="${seconds}" -max_len=8192 \
    -print_final_stats=1 -artifact_prefix="${artifacts}/" -close_fd_mask=1 2>"${log}"
status=$?
set -e
crashes=$(find "${artifacts}" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb|new_units_added)' "${log}" || true
grep -E 'cov: ' "${log}" | tail -1 || true
echo "fuzz seconds: ${seconds}  libFuzzer exit status: ${status}  crash/timeout/oom artifacts: ${crashes}"
[[ "${crashes}" -eq 0 && "${status}" -eq 0 ]]
