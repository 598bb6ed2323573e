#!/usr/bin/env bash
# The md flags of a sweep run's length (paper/sweep.mk), from the collision rate of the run before
# it, so that each run costs about its cap in collisions whatever its point's rate:
#
#   tools/sweep-durations.sh KNUDSEN relax PILOT.json REPLICAS MIN MAX CAP
#     --duration D: the relaxation run, D = CAP / (REPLICAS x the pilot's collisions per t0),
#     within [MIN, MAX];
#   tools/sweep-durations.sh KNUDSEN average RELAX.json REPLICAS MIN MAX CAP TRANSIENT
#     --duration D --max-duration M --max-collisions CAP: the averaging run's rounds, a first
#     round of a quarter of what the cap leaves after the transient (at the relaxation run's rate),
#     within [MIN, MAX], and up to four times that; md ends the rounds at the target error or
#     before the one that would pass CAP. Four rounds at most keep the batches of a run (1024 in
#     its first round) at most 4096 per replica.
# Lengths are rounded to three significant digits (they are in the run's output either way).
set -euo pipefail
kn=$1 kind=$2 from=$3 replicas=$4 min=$5 max=$6 cap=$7
collisions=$("$kn" extract --in "$from" --key /meta/collisions)
t=$("$kn" extract --in "$from" --key /meta/averaged_time_t0)
case $kind in
  relax)
    awk -v c="$collisions" -v t="$t" -v r="$replicas" -v lo="$min" -v hi="$max" -v cap="$cap" 'BEGIN {
      rate = c / t; d = cap / (r * rate); if (d < lo) d = lo; if (d > hi) d = hi
      printf "--duration %.3g\n", d }' ;;
  average)
    transient=$8
    awk -v c="$collisions" -v t="$t" -v r="$replicas" -v lo="$min" -v hi="$max" -v cap="$cap" -v tr="$transient" 'BEGIN {
      rate = c / t; left = cap / (r * rate) - tr; d = left / 4; if (d < lo) d = lo; if (d > hi) d = hi
      m = 4 * d; if (m > hi) m = hi; if (m < d) m = d
      printf "--duration %.3g --max-duration %.3g --max-collisions %.17g\n", d, m, cap }' ;;
  *) echo "sweep-durations: kind must be relax or average (got '$kind')" >&2; exit 2 ;;
esac
