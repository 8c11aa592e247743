# SPDX-License-Identifier: MIT
# Sourced by the scripts that start a server: sets RCSSSERVER_BIN from $RCSSSERVER or PATH,
# or stops the calling script with a clear message. rc2d never ships or builds the server.
RCSSSERVER_BIN=${RCSSSERVER:-$(command -v rcssserver || true)}
if [ -z "$RCSSSERVER_BIN" ] || [ ! -x "$RCSSSERVER_BIN" ]; then
  echo "$(basename "$0"): no rcssserver (set RCSSSERVER or put it on PATH)" >&2
  exit 2
fi
