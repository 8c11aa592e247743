#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command on a fresh Debian 12 machine: install the Debian packages rc2d needs, build in
# release mode, then run the main job on the embedded default (the in-process simulator, no
# rcssserver needed): the intercept table of every policy on the canonical situation set.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config libeigen3-dev libboost-dev libboost-system-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libspdlog-dev libfmt-dev
          nlohmann-json3-dev libtomlplusplus-dev zlib1g-dev libnanoflann-dev python3 python3-matplotlib
          python3-numpy libopenmpi-dev openmpi-bin)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "== installing: ${missing[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
fi

./scripts/build.sh
./scripts/main_job.sh
