#!/usr/bin/env bash
# make test-e2e: the main job as a newcomer meets it, in a fresh clone of this repository's HEAD,
# with the binaries of BUILD (made from the same sources, make PREBUILT=1) so that knudsen is
# not compiled twice.
#
#   tools/e2e-test.sh BUILD
#
#   1. make all (FIDELITY=best): every MD run is taken from the release, none is run, and the
#      report is built and names the release on its title page;
#   2. a second make all runs nothing;
#   3. one scene edited (fig1's e): exactly fig1's MD and relaxation runs run, at default
#      fidelity, the models, figures and report that read them are remade, and the report marks
#      fig1 as run now;
#   4. an MD run asked for by its .csv in a fresh clone; a second make that wants a run another
#      make is running waits and takes its result; a make killed while it waits leaves the
#      other's finished result in place;
#   5. a sweep of the user's own (paper/sweeps/mine.json): make sweep SWEEP=mine makes its map and
#      figure, and an edit of one axis value runs exactly the point it changed.
# A failure names the step and keeps the clone and its logs.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "${1:-$here/build}")
fail() {
  echo "test-e2e: $*" >&2
  exit 1
}
[ -x "$build/knudsen" ] || fail "no binary $build/knudsen (make build)"
work=$(mktemp -d /tmp/knudsen-e2e.XXXXXX)
git clone --quiet "$here" "$work/clone" || fail "git clone of $here failed"
cd "$work/clone" || exit 1
mk() { make --no-print-directory BUILD="$build" PREBUILT=1 "$@"; }
md_runs() { grep -E "knudsen md |knudsen-bench-md_work_precision" "$1" | grep -v "md-lock: " || true; }

# 1. From the release.
t=$(date +%s)
mk all > "$work/all.log" 2>&1 || { tail -30 "$work/all.log"; fail "make all failed in a fresh clone (log: $work/all.log)"; }
[ -f paper/report.pdf ] || fail "make all made no paper/report.pdf (log: $work/all.log)"
[ -z "$(md_runs "$work/all.log")" ] || fail "make all ran MD although the release holds every scene: $(md_runs "$work/all.log" | head -3)"
grep -q "make all: from the release" "$work/all.log" || fail "make all did not say what it takes from the release"
grep -q "Taken from the paper-fidelity release" paper/generated/report-numbers.tex \
  || fail "the report does not name the release on its title page"
echo "test-e2e: make all in a fresh clone: the report from the release, no MD, $(($(date +%s) - t)) s"

# 2. Nothing left to do.
# (make -n: every recipe a second make all would run; the package check runs every time.)
again=$(mk -n FIDELITY=best pipeline-all | grep -v '^tools/ensure-packages.sh ')
[ -z "$again" ] || fail "a second make all would run again: $(head -5 <<< "$again")"
echo "test-e2e: a second make all runs nothing"

# 3. One scene edited.
sed -i 's/"e": 0.99,/"e": 0.995,/' paper/scenes/fig1.json
grep -q '"e": 0.995,' paper/scenes/fig1.json || fail "could not edit paper/scenes/fig1.json"
t=$(date +%s)
mk all > "$work/edit.log" 2>&1 || { tail -30 "$work/edit.log"; fail "make all after editing fig1 failed (log: $work/edit.log)"; }
ran=$(md_runs "$work/edit.log")
[ "$(grep -c . <<< "$ran")" -eq 3 ] && [ -z "$(grep -v 'scenes/fig1.json' <<< "$ran")" ] \
  || fail "editing fig1 should run fig1's MD and its two relaxation runs, nothing else; it ran: $ran"
[ "$(cat data/sources/fig1.txt)" = "run default" ] || fail "data/sources/fig1.txt says '$(cat data/sources/fig1.txt)', not 'run default'"
[ "$(cat data/sources/fig5-N187.txt)" = "release match" ] || fail "fig5-N187 is no longer taken from the release"
grep -q 'kn@fig1@source\\endcsname{run by this build at default' paper/generated/report-numbers.tex \
  || fail "the report does not mark fig1 as run by this build at default fidelity"
[ paper/report.pdf -nt paper/scenes/fig1.json ] || fail "the report was not remade after the edit"
grep -q "figures/fig5" "$work/edit.log" && fail "editing fig1 remade a figure of the N = 187/567 scenes"
echo "test-e2e: editing fig1 ran exactly its MD (3 runs) and remade its figures and the report, $(($(date +%s) - t)) s"

# 4. Two makes, one MD run. The run is asked for by its .csv, as a figure asks: a prerequisite
# given to one of an MD run's two files only (as the rare-event reference data/release/... once
# was) fails here. The other make is played by a process that holds the run's lock and writes its
# result (a copy of the first one) when it lets go, so that the order of events is fixed.
target=data/fig3a-quick.csv
mk FIDELITY=quick "$target" > "$work/first.log" 2>&1 || fail "make $target failed in a fresh clone (log: $work/first.log)"
cp data/fig3a-quick.json "$work/" && cp "$target" "$work/"
lock=data/locks/fig3a-quick.json.lock
# other_make SECONDS: takes the lock, says so, writes the result after SECONDS and keeps the lock
# for as long again.
other_make() {
  ( flock 9; touch "$work/locked"; sleep "$1"; cp "$work/fig3a-quick.json" "$work/fig3a-quick.csv" data/; sleep "$1" ) 9> "$lock" &
  holder=$!
  for _ in $(seq 600); do [ -e "$work/locked" ] && break; sleep 0.1; done
  [ -e "$work/locked" ] || fail "the stand-in for the other make did not get the lock"
  rm -f "$work/locked"
}
touch paper/scenes/fig3a.json
other_make 3
mk FIDELITY=quick "$target" > "$work/second.log" 2>&1 || fail "the second make of $target failed (log: $work/second.log)"
wait "$holder"
grep -q "waiting for it" "$work/second.log" && grep -q "was made by the other make" "$work/second.log" \
  || fail "the second make did not wait for the running MD and take its result (log: $work/second.log)"
# The other make finishes the run while this one waits, and this one is then killed. make deletes a
# target whose file changed under a killed recipe unless it is precious: the MD outputs are.
touch paper/scenes/fig3a.json
other_make 10
setsid make --no-print-directory BUILD="$build" PREBUILT=1 FIDELITY=quick "$target" > "$work/killed.log" 2>&1 &
waiter=$!
for _ in $(seq 600); do grep -q "waiting for it" "$work/killed.log" && break; sleep 0.1; done
grep -q "waiting for it" "$work/killed.log" || fail "the make did not wait for the lock (log: $work/killed.log)"
for _ in $(seq 600); do [ "$target" -nt paper/scenes/fig3a.json ] && break; sleep 0.1; done
[ "$target" -nt paper/scenes/fig3a.json ] || fail "the stand-in for the other make did not write $target"
kill -TERM -- -"$waiter"
wait "$waiter" 2> /dev/null
kill "$holder" 2> /dev/null
wait "$holder" 2> /dev/null
for f in "$target" data/fig3a-quick.json; do
  [ -f "$f" ] || fail "killing a waiting make deleted $f, which the other make had finished (log: $work/killed.log)"
done
echo "test-e2e: a second make waited for the running MD and took its result; killing a waiting make deleted nothing"

# 5. A sweep of one's own: two points of N = 2 from one start, short runs.
cat > paper/sweeps/mine.json << 'EOF'
{"base": "fig5-N187", "N": [2], "N_epsilon": [0.01, 1], "starts": ["cluster"], "replicas": 2,
 "passage": {"cluster": {"duration": 500, "max-duration": 2000, "max-collisions": 2e6}}}
EOF
mk sweep SWEEP=mine > "$work/sweep.log" 2>&1 || { tail -30 "$work/sweep.log"; fail "make sweep SWEEP=mine failed (log: $work/sweep.log)"; }
[ -f figures/sweep-mine.pdf ] && [ -f data/sweeps/mine/map.json ] || fail "make sweep SWEEP=mine made no map or figure (log: $work/sweep.log)"
[ "$(md_runs "$work/sweep.log" | grep -c .)" -eq 2 ] \
  || fail "a sweep of 2 points from one start should run 2 MD runs (one first-passage run each): $(md_runs "$work/sweep.log")"
sed -i 's/"N_epsilon": \[0.01, 1\]/"N_epsilon": [0.01, 0.3]/' paper/sweeps/mine.json
mk sweep SWEEP=mine > "$work/sweep-edit.log" 2>&1 || fail "make sweep after the edit failed (log: $work/sweep-edit.log)"
ran=$(md_runs "$work/sweep-edit.log")
[ "$(grep -c . <<< "$ran")" -eq 1 ] && [ -z "$(grep -v 'N2-Ne0.3' <<< "$ran")" ] \
  || fail "editing one axis value should run that point's one MD run, nothing else; it ran: $ran"
echo "test-e2e: a sweep of one's own made its map; editing one value ran exactly its point"
cd / && rm -rf "$work"
echo "test-e2e: passed"
