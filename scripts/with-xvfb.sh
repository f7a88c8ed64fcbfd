#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Runs a command with DISPLAY set to one virtual X server (Xvfb, Mesa's llvmpipe draws),
# started for this command alone and stopped after it; exits with the command's status.
#   scripts/with-xvfb.sh ctest --test-dir build
# The server runs with -noreset: by default an X server resets when its last client
# disconnects, and a client that connects during that reset is refused ("bad X server
# connection"). That was the start-up failure seen about once in ten full test runs with
# xvfb-run, whose server resets between one test's window and the next. The script waits
# until the server accepts connections (-displayfd writes the display number only then).
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: scripts/with-xvfb.sh COMMAND [ARGUMENTS...]" >&2
  exit 2
fi

ready="$(mktemp)"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$ready" 2>/dev/null &
server=$!
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null; rm -f "$ready"' EXIT
for _ in $(seq 1 200); do
  [ -s "$ready" ] && break
  if ! kill -0 "$server" 2>/dev/null; then
    echo "with-xvfb: Xvfb did not start" >&2
    exit 1
  fi
  sleep 0.05
done
if [ ! -s "$ready" ]; then
  echo "with-xvfb: Xvfb did not accept connections within 10 s" >&2
  exit 1
fi
export DISPLAY=":$(head -n 1 "$ready")"
status=0
"$@" || status=$?
exit "$status"
