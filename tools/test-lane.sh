#!/usr/bin/env bash
# tools/test-lane.sh LANE MAKE STAGE... : make test's lane LANE, its stages one after the other
# (each a make target), every line of output prefixed with [LANE], each stage followed by its wall
# and CPU time. Stops at the first stage that fails, with its status.
set -uo pipefail
lane=$1 mk=$2
shift 2
for stage in "$@"; do
  TIMEFORMAT="make test: $stage: %R s wall, %U s user + %S s system CPU"
  { time $mk "$stage"; } 2>&1 | sed -u "s/^/[$lane] /"
  rc=${PIPESTATUS[0]}
  if [ "$rc" -ne 0 ]; then
    echo "[$lane] make test: $stage failed (status $rc)"
    exit "$rc"
  fi
done
