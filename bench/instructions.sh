#!/bin/sh
# Instructions per collision, counted by callgrind: exact, and unaffected by the machine's load
# (which has no hardware counters). Each figure is marginal: two runs that differ only in their
# length, the difference of their instruction counts divided by the difference of their
# collisions, so that start-up, transient and output cancel. Three parts at N = 20, 187, 567:
#   observers: `knudsen md` as a production run has it (the default observers of a scene: exact
#              profile in batches, E_exch, trace off), the issue-31 command at a shorter length;
#   engine:    the chain with no observer (knudsen-bench-md_engine --count engine);
#   tree:      the engine's event tree alone, replaying the updates of a floor run
#              (knudsen-bench-md_engine --count tree), per rod-rod collision of that run.
# Usage: bench/instructions.sh [BUILD_DIR]   (SCALE=K multiplies every length; 1 takes 1-3 min)
set -eu
build=${1:-build}
scale=${SCALE:-1}
if ! command -v valgrind >/dev/null 2>&1; then
  echo "instructions: valgrind is not installed, no instruction counts (apt-get install valgrind)"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Instructions of one command (callgrind's total); its stdout goes to $tmp/out.
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" >"$tmp/out" 2>"$tmp/err" || {
    cat "$tmp/err" >&2
    exit 1
  }
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/err"
}
md_collisions() { grep -o '"collisions": *[0-9]*' "$tmp/x.json" | head -1 | grep -o '[0-9]*$'; }

# marginal PART N E LENGTH: instructions per collision between LENGTH and 2 LENGTH.
marginal() {
  part=$1 n=$2 e=$3 len=$4
  for f in 1 2; do
    l=$(awk -v a="$len" -v f="$f" -v s="$scale" 'BEGIN { print a * f * s }')
    case $part in
      observers)
        i=$(count "$build/knudsen" md --N "$n" --L 1000 --d 1 --e "$e" --init cluster --transient 10 \
          --duration "$l" --replicas 1 --threads 1 --bin 1 --quiet --out "$tmp/x.json")
        c=$(md_collisions) ;;
      engine | tree)
        i=$(count "$build/knudsen-bench-md_engine" --count "$part" "$n" "$e" "$l")
        c=$(cat "$tmp/out") ;;
    esac
    eval "i$f=$i c$f=$c"
  done
  awk -v i1="$i1" -v i2="$i2" -v c1="$c1" -v c2="$c2" 'BEGIN { printf "%8.0f", (i2 - i1) / (c2 - c1) }'
}

echo "instructions per collision (callgrind, marginal between two lengths; bench/instructions.sh)"
printf "%5s %-7s %9s %8s %8s\n" N e observers engine tree
# Lengths: md and engine in t0 (about 0.5-1.5 10^6 collisions more in the longer run), tree in
# replays of 3 10^5 events.
for row in "20 0.99 15000 15000 1" "187 0.9999 2000 2000 1" "567 0.9999 75 75 1"; do
  set -- $row
  printf "%5d %-7s" "$1" "$2"
  marginal observers "$1" "$2" "$3"
  printf " "
  marginal engine "$1" "$2" "$4"
  printf " "
  marginal tree "$1" "$2" "$5"
  echo
done
