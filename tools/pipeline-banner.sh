#!/usr/bin/env bash
# tools/pipeline-banner.sh FIDELITY RUN_FIDELITY "TAKEN..." RELEASE RELAX_SCALE [RUN:RxDxS]...
#
# What make all is about to do: the MD runs it takes from the release and those it runs, with
# the CPU the runs need by their plans (data/plan/RUN[-fidelity].mk, from each scene's
# calibration on this machine). RUN:RxDxS adds the scene's relaxation runs: R replicas of D t0
# times RELAX_SCALE (the fidelity's, paper/pipeline.mk) from each of S starts, at the collision
# rate of its steady state (a lower bound for a homogeneous start, whose hot gas collides more).
set -euo pipefail
fidelity=$1 run_fidelity=$2 taken=$3 release=$4 scale=$5
shift 5
sfx=
case $fidelity in
  best) ;;
  *) sfx=-$fidelity ;;
esac
if [ -n "$taken" ]; then
  echo "make all: from the release ($release, the paper's 5e7 t0 a profile): $taken"
fi
[ $# -gt 0 ] || { echo "make all: no MD to run"; exit 0; }
total=0 names=()
for spec in "$@"; do
  run=${spec%%:*} relax=${spec#*:}
  plan=data/plan/$run$sfx.mk
  cpu=$(awk -v relax="$relax" -v scale="$scale" '
    /collisions per t0/ { match($0, /then [0-9.e+-]+ collisions per t0, [0-9.e+-]+ collisions per CPU/)
                          split(substr($0, RSTART, RLENGTH), w, " "); per_t0 = w[2]; rate = w[6] }
    $1 == "#run" { run_cpu = $6 }
    END { split(relax, r, "x"); printf "%.0f", run_cpu + r[1] * r[2] * scale * r[3] * per_t0 / rate }' "$plan")
  total=$((total + cpu))
  names+=("$run (${cpu} CPU s)")
done
echo "make all: run now at $run_fidelity fidelity, with their relaxation runs: ${names[*]}; about $total CPU s in all"
