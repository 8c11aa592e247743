#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The ctest property test (label golden_server): scripts/fidelity_check.sh on a seed nobody
# has seen (FIDELITY_SEED, else drawn from the clock), FIDELITY_CASES cases per class
# (default 20, every class, every player type). Exits 77 (ctest: skipped) without rcssserver.
set -uo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
SEED=${FIDELITY_SEED:-$(( ($(date +%s) ^ $$) % 1000000 ))}
echo "fidelity_check_fresh: seed $SEED (rerun with FIDELITY_SEED=$SEED)"
exec "$HERE/scripts/fidelity_check.sh" "$SEED" --cases "${FIDELITY_CASES:-20}"
