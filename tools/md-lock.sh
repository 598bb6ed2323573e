#!/usr/bin/env bash
# tools/md-lock.sh TARGET PREREQUISITE... -- COMMAND...
#
# Runs an MD run's COMMAND holding a lock of its own, data/locks/<TARGET's name>.lock (flock), so
# that two makes in one tree never run the same MD at once (they would write the same checkpoint,
# and each would count the CPU twice). A make that finds the lock taken says so, waits, and then,
# if TARGET is now newer than every PREREQUISITE, takes it as made by the other make instead of
# running it again.
set -euo pipefail
[ $# -ge 3 ] || { echo "md-lock: usage: tools/md-lock.sh TARGET PREREQUISITE... -- COMMAND..." >&2; exit 2; }
target=$1
shift
prereqs=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  prereqs+=("$1")
  shift
done
[ "${1:-}" = -- ] && [ $# -ge 2 ] || { echo "md-lock: no -- COMMAND after the prerequisites of $target" >&2; exit 2; }
shift
mkdir -p data/locks
lock=data/locks/$(basename "$target").lock
exec 9> "$lock"
if ! flock -n 9; then
  echo "md-lock: $target is being made by another make in this tree; waiting for it ($lock)" >&2
  flock 9
  fresh=yes
  [ -e "$target" ] || fresh=
  for p in "${prereqs[@]}"; do
    [ -n "$fresh" ] && [ "$target" -nt "$p" ] || fresh=
  done
  if [ -n "$fresh" ]; then
    echo "md-lock: $target was made by the other make; not running it again" >&2
    exit 0
  fi
fi
"$@"
