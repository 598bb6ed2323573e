#!/usr/bin/env bash
# tools/or-failed.sh OUT [--from IN]... -- COMMAND...
#
# A sweep's run that cannot be made is a result, not a broken pipeline: a point with N(1 - e^2)
# well above 1 collapses, and the engine's watchdog stops it with exit status 2 and the line
# "knudsen md: error: inelastic collapse at t = ..." (src/engine/collapse_watch.cpp). Runs
# COMMAND; if it exits so, writes OUT as {"failed": "<that line>"} and succeeds, so the map says
# what happened at that point. If an IN is such a record, COMMAND is not run and OUT records it.
# Any other failure is passed on: a usage error (also status 2, with another message: a
# mistyped parameter, a missing file) or a bug stops make, and leaves no OUT.
set -uo pipefail
[ $# -ge 3 ] || { echo "or-failed: usage: tools/or-failed.sh OUT [--from IN]... -- COMMAND..." >&2; exit 2; }
out=$1
shift
record() {
  local msg=${1//\\/\\\\}
  msg=${msg//\"/\\\"}
  printf '{"failed": "%s"}\n' "$msg" > "$out.tmp" && mv "$out.tmp" "$out"
}
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  [ "$1" = --from ] && [ $# -ge 2 ] || { echo "or-failed: expected --from IN or -- before the command" >&2; exit 2; }
  if grep -q '^{"failed": ' "$2" 2>/dev/null; then
    record "$(basename "$2") failed: $(sed -n 's/^{"failed": "\(.*\)"}$/\1/p' "$2")"
    exit 0
  fi
  shift 2
done
shift
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" 2> >(tee "$err" >&2)
status=$?
wait
last=$(grep -v '^$' "$err" | tail -1 | tr -d '\r')
if [ "$status" -eq 2 ] && [[ $last =~ ^knudsen\ [a-z-]+:\ error:\ inelastic\ collapse\ at\ t\ = ]]; then
  record "$last"
  echo "or-failed: $out records the failure: $last" >&2
  exit 0
fi
[ "$status" -eq 2 ] && echo "or-failed: not a failure of the point (no inelastic collapse), so not recorded: $last" >&2
exit "$status"
