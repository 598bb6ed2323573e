#!/usr/bin/env bash
# Runs every bad input listed below against the knudsen binary and writes docs/bad-input.md
# with the exit status and the first line the user sees on stderr, so the page cannot drift
# from the program. Fails (exit 1) when an input is not refused with one line and exit status 2
# within the time limit, or leaves a file behind.
#   tools/bad-input-table.sh [BINARY] [OUTPUT.md]     (defaults: build/knudsen, docs/bad-input.md)
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$here/build/knudsen}")
out=$(realpath -m "${2:-$here/docs/bad-input.md}")
limit=60
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

printf '{"N": 20, "e": 0.99, "duration": 1' > truncated.json
printf '[1, 2]' > array.json
printf '{"N": 20, "colour": "red"}' > unknown-key.json
printf '{"N": "many"}' > wrong-type.json
printf '{"N": 1.5}' > fractional.json
printf '{"e": 4955161E30049551}' > overflow.json
# A real checkpoint (the run is killed after 3 s), a damaged one, and a file that is none.
run=(md --N 187 --transient 5000 --duration 100000 --quiet --out killed.json --checkpoint run.ckpt --checkpoint-every 0)
"$bin" "${run[@]}" 2>/dev/null &
sleep 3
kill -KILL $! 2>/dev/null
wait $! 2>/dev/null
[[ -f run.ckpt ]] || { echo "bad-input-table: no checkpoint written within 3 s" >&2; exit 1; }
head -c 2000 run.ckpt > damaged.ckpt
printf '{"N": 20}' > not-a-checkpoint.ckpt
rm -f run.ckpt.tmp.* ./*.probe.*
# An md result that discarded a transient, which the relaxation analysis refuses.
"$bin" md --N 20 --duration 10 --transient 1 --replicas 2 --quiet --out with-transient.json 2>/dev/null

# Sweep files: a base scene and a valid sweep to spoil one key at a time.
mkdir -p scenes
printf '{"N": 20, "e": 0.99, "duration": 10}' > scenes/base.json
runs='"passage": {"cluster": {"duration": 10, "max-duration": 100, "max-collisions": 1e6}}'
printf '{"base": "base", "N": [20], "N_epsilon": [0.1], "starts": ["cluster"], "replicas": 4, "axis": [1], %s}' "$runs" > sweep-unknown.json
printf '{"base": "base", "N": [20], "N_epsilon": [0.1], "e": [0.9], "starts": ["cluster"], "replicas": 4, %s}' "$runs" > sweep-both.json
printf '{"base": "base", "N": [20], "e": [0], "starts": ["cluster"], "replicas": 4, %s}' "$runs" > sweep-e.json
printf '{"base": "base", "N": [20], "N_epsilon": [0.1], "starts": ["hot"], "replicas": 4, %s}' "$runs" > sweep-start.json
printf '{"base": "none", "N": [20], "N_epsilon": [0.1], "starts": ["cluster"], "replicas": 4, %s}' "$runs" > sweep-base.json

# One case a line: a description, then the arguments after `knudsen` (eval'ed, so quoting works).
cases=(
  "no command at all|"
  "an unknown command|frobnicate"
  "a required parameter missing|md --out o.json"
  "the output file missing|md --duration 1"
  "an unknown flag|md --duration 1 --out o.json --colour red"
  "a flag without its value|md --duration 1 --out o.json --N"
  "another command's parameter as a flag|md --duration 1 --out o.json --C 812"
  "a flag given twice|md --duration 1 --out o.json --N 5 --N 6"
  "a stray positional argument|md --duration 1 --out o.json extra"
  "N = 0|md --duration 1 --out o.json --N 0"
  "a target error with one replica|md --duration 1 --out o.json --target-error 0.01 --max-duration 10"
  "replicas-at-most 0|md --duration 1 --out o.json --replicas 4 --replicas-at-most 0"
  "N negative|md --duration 1 --out o.json --N -5"
  "N not an integer|md --duration 1 --out o.json --N 1e3"
  "N beyond 1e8|md --duration 1 --out o.json --N 99999999999"
  "N beyond 64 bits|md --duration 1 --out o.json --N 99999999999999999999999"
  "e = 0|md --duration 1 --out o.json --e 0"
  "e > 1|md --duration 1 --out o.json --e 1.5"
  "e = nan|md --duration 1 --out o.json --e nan"
  "e not a number|md --duration 1 --out o.json --e abc"
  "e empty|md --duration 1 --out o.json --e ''"
  "e with trailing text|md --duration 1 --out o.json --e 0.9x"
  "d negative|md --duration 1 --out o.json --d -1"
  "rods that do not fit (N d >= L)|md --duration 1 --out o.json --N 20 --L 10"
  "T0 = 0|md --duration 1 --out o.json --T0 0"
  "duration = 0|md --duration 0 --out o.json"
  "duration negative|md --duration -1 --out o.json"
  "duration infinite|md --duration inf --out o.json"
  "transient negative|md --duration 1 --transient -1 --out o.json"
  "bin = 0|md --duration 1 --out o.json --bin 0"
  "more than a million bins|md --duration 1 --out o.json --bin 1e-9"
  "more than 1e7 trace samples|md --duration 1 --out o.json --trace-every 1e-12"
  "an unknown initial condition|md --duration 1 --out o.json --init ring"
  "a negative seed|md --duration 1 --out o.json --seed -1"
  "a snapshot time that is not a number|md --duration 1 --out o.json --snapshot-at 0,soon"
  "a snapshot time after the run|md --duration 1 --transient 2 --out o.json --snapshot-at 0,5"
  "a negative snapshot time|md --duration 1 --out o.json --snapshot-at -1"
  "an unknown part in observe|md --duration 1 --out o.json --observe profile,density"
  "an output directory that does not exist|md --duration 1 --out /nonexistent/dir/o.json"
  "a rare-state reference of another system|md --duration 1 --N 30 --out o.json --rare-reference with-transient.json"
  "a rare-state reference that does not exist|md --duration 1 --out o.json --rare-reference missing.json"
  "relaxation: a run that discarded a transient|relaxation --in with-transient.json --out r.json"
  "relaxation: an md result that does not exist|relaxation --in missing.json --out r.json"
  "sweep: an unknown key|sweep --sweep sweep-unknown.json --scenes scenes --dir s"
  "sweep: both e and N_epsilon|sweep --sweep sweep-both.json --scenes scenes --dir s"
  "sweep: e = 0 on its axis|sweep --sweep sweep-e.json --scenes scenes --dir s"
  "sweep: an unknown start|sweep --sweep sweep-start.json --scenes scenes --dir s"
  "sweep: a base scene that does not exist|sweep --sweep sweep-base.json --scenes scenes --dir s"
  "sweep: no sweep file|sweep --sweep missing.json --dir s"
  "md: max-collisions without max-duration|md --duration 1 --out o.json --max-collisions 1e6"
  "md: max-collisions 0|md --duration 1 --out o.json --max-duration 2 --max-collisions 0"
  "md: after-clustering without max-duration|md --duration 1 --out o.json --after-clustering 1e4"
  "md: after-clustering 0|md --duration 1 --out o.json --max-duration 2 --after-clustering 0"
  "md: partial the same file as out|md --duration 1 --out o.json --max-duration 2 --partial o.json"
  "passage: a directory that does not exist|passage --dir no-such-dir --scenes fig1 --out o.json"
  "passage: no scene with a result|passage --dir . --scenes fig1,fig3a --out o.json"
  "check: a missing-data rule it does not know|check --missing maybe"
  "collision: rods that do not approach|collision --e 0.9 --v1 -0.4 --v2 1 --out o.json"
  "collision: e outside (0, 1]|collision --e 1.2 --v1 1 --v2 -0.4 --out o.json"
  "collision: a velocity missing|collision --e 0.9 --v1 1 --out o.json"
  "an output name that is not UTF-8|md --duration 1 --out \$'o\\xee.json'"
  "a scene file that does not exist|md --scene missing.json --out o.json"
  "a scene file that is not valid JSON|md --scene truncated.json --out o.json"
  "a scene file that is not an object|md --scene array.json --out o.json"
  "a scene key no command knows|md --scene unknown-key.json --duration 1 --out o.json"
  "a scene value of the wrong type|md --scene wrong-type.json --duration 1 --out o.json"
  "a fractional N in a scene|md --scene fractional.json --duration 1 --out o.json"
  "a scene number beyond double range|md --scene overflow.json --duration 1 --out o.json"
  "inelastic collapse (N(1-e^2) = 35.5)|md --N 187 --e 0.9 --init homogeneous --duration 100 --quiet --out o.json"
  "a negative TC time|md --duration 1 --out o.json --tc -1"
  "a negative checkpoint interval|md --duration 1 --out o.json --checkpoint c.ckpt --checkpoint-every -1"
  "a checkpoint in a directory that does not exist|md --duration 1 --out o.json --checkpoint /nonexistent/c.ckpt"
  "resuming from a file that does not exist|md --duration 1 --out o.json --resume missing.ckpt"
  "resuming from a file that is not a checkpoint|md --duration 1 --out o.json --resume not-a-checkpoint.ckpt"
  "resuming from a damaged (truncated) checkpoint|md --N 187 --transient 5000 --duration 100000 --quiet --out o.json --resume damaged.ckpt"
  "resuming with other parameters (e changed)|md --N 187 --e 0.999 --transient 5000 --duration 100000 --quiet --out o.json --resume run.ckpt"
)
cases+=("${KNUDSEN_EXTRA_BAD_INPUTS[@]+"${KNUDSEN_EXTRA_BAD_INPUTS[@]}"}")

status=0
{
  echo "# Bad input and what the user sees"
  echo
  echo "Generated by \`tools/bad-input-table.sh\` from the program itself (do not edit by hand)."
  echo "Every bad input is refused with one line on stderr and exit status 2, before any long"
  echo "computation and without creating an output file; none takes more than $limit s (the"
  echo "inelastic collapse is the slowest: it is detected after 2^24 collisions, a few seconds)."
  echo
  echo "| Input | Command (after \`knudsen\`) | Exit | What the user sees |"
  echo "|---|---|---|---|"
} > "$work/table.md"
for c in "${cases[@]}"; do
  what=${c%%|*}
  args=${c#*|}
  rm -f o.json o.json.* ./*.tmp.* ./*.probe.* 2>/dev/null
  before=$(ls)
  eval "timeout $limit \"\$bin\" $args" > stdout.txt 2> stderr.txt
  code=$?
  first=$(head -n 1 stderr.txt)
  lines=$(wc -l < stderr.txt)
  problem=""
  [[ $code -eq 124 ]] && problem="hangs (killed after $limit s)"
  [[ -z "$problem" && $code -ne 2 ]] && problem="exit status $code, not 2"
  [[ -z "$problem" && $lines -ne 1 && "$what" != "no command at all" ]] && problem="$lines lines on stderr"
  leftovers=$(comm -13 <(echo "$before") <(ls) | grep -v -E '^(stdout|stderr)\.txt$' || true)
  [[ -z "$problem" && -n "$leftovers" ]] && problem="left a file behind ($leftovers)"
  if [[ -n "$problem" ]]; then
    echo "bad-input-table: '$what' ($args): $problem" >&2
    status=1
  fi
  esc() { sed -e 's/|/\\|/g' -e 's/`/\\`/g'; }
  printf '| %s | `%s` | %s | %s |\n' "$what" "$(echo "$args" | esc)" "$code" \
    "$(echo "${first:-(nothing)}" | esc)${problem:+ **($problem)**}" >> "$work/table.md"
done
mkdir -p "$(dirname "$out")"
mv "$work/table.md" "$out.tmp.$$" && mv "$out.tmp.$$" "$out"
exit $status
