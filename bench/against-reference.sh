#!/bin/bash
# The md summaries of default-fidelity runs against long reference runs of the same scenes with
# other seeds (at least 10x the averaging time): for dilute_n, plateau_T and spread_S each run
# must be flagged not converged, or lie within 3 of its own reported errors of the reference.
#
#   bench/against-reference.sh [--seeds S1,S2,...] [--scenes "A B ..."] [--ref DIR] [--data DIR]
#
# Without --seeds it reads data/<scene>-default.json (made by `make data FIDELITY=default`); with --seeds it runs the
# scene at default fidelity once per seed (into a temporary directory) and compares each. Runs
# and references (REF/<scene>-long.json) are both read through `knudsen merge`, so that their
# summaries are made by this binary's rules, whichever build ran them. Exit status 1 when any
# comparison fails.
set -euo pipefail
KNUDSEN=${KNUDSEN:-build/knudsen}
REF=data/reference
DATA=data
SCENES="fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567"
SEEDS=""
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) SEEDS=${2//,/ }; shift 2 ;;
    --scenes) SCENES=$2; shift 2 ;;
    --ref) REF=$2; shift 2 ;;
    --data) DATA=$2; shift 2 ;;
    *) echo "against-reference: unknown argument $1 (known: --seeds, --scenes, --ref, --data)" >&2; exit 2 ;;
  esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
get() { "$KNUDSEN" extract --in "$1" --key "$2"; }
pass=0 fail=0
printf '%-14s %-6s %-10s %-32s %-28s %8s %s\n' scene seed observable "value +- error" "reference +- error" "dev/err" verdict
compare() {  # scene, seed label, run file, reference file
  for q in dilute_n plateau_T spread_S; do
    v=$(get "$3" /meta/observables/$q/value) e=$(get "$3" /meta/observables/$q/error)
    c=$(get "$3" /meta/observables/$q/converged)
    rv=$(get "$4" /meta/observables/$q/value) re=$(get "$4" /meta/observables/$q/error)
    dev=$(awk -v v="$v" -v e="$e" -v r="$rv" 'BEGIN { printf "%.2f", (v - r) / e }')
    if [ "$c" = "false" ]; then verdict="not converged (flagged)"; pass=$((pass + 1))
    elif awk -v d="$dev" 'BEGIN { exit !(d <= 3 && d >= -3) }'; then verdict="within 3 errors"; pass=$((pass + 1))
    else verdict="FAIL: converged but $dev errors away"; fail=$((fail + 1)); fi
    printf '%-14s %-6s %-10s %-32s %-28s %8s %s\n' "$1" "$2" $q "$v +- $e" "$rv +- $re" "$dev" "$verdict"
  done
}
for s in $SCENES; do
  "$KNUDSEN" merge "$REF/$s-long.json" --out "$tmp/$s-ref.json"
  if [ -z "$SEEDS" ]; then
    "$KNUDSEN" merge "$DATA/$s-default.json" --out "$tmp/$s.json"
    compare "$s" "scene" "$tmp/$s.json" "$tmp/$s-ref.json"
  else
    for seed in $SEEDS; do
      "$KNUDSEN" md --scene "paper/scenes/$s.json" --seed "$seed" --threads 2 --quiet --out "$tmp/$s-$seed.json"
      compare "$s" "$seed" "$tmp/$s-$seed.json" "$tmp/$s-ref.json"
    done
  fi
done
echo "against-reference: $pass passed (within 3 errors or flagged not converged), $fail failed"
[ "$fail" -eq 0 ]
