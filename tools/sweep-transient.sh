#!/usr/bin/env bash
# tools/sweep-transient.sh KNUDSEN STEM: the transient of a sweep's averaging run, in t0, from
# its relaxation run STEM-relax.json and its analysis STEM-relaxation.json: the transient the
# relaxation asked for, or the relaxation run's whole length where it asked for more than the run
# covered or could not say, or where the analysis failed (the map then calls the point's
# relaxation unresolved).
set -euo pipefail
kn=$1 stem=$2
need=null
if ! grep -q '^{"failed": ' "$stem-relaxation.json"; then
  need=$("$kn" extract --in "$stem-relaxation.json" --key /transient_needed_t0)
fi
len=$("$kn" extract --in "$stem-relax.json" --key /meta/averaged_time_per_replica_t0)
awk -v t="$need" -v l="$len" 'BEGIN { if (t == "null" || t + 0 > l + 0) print l; else print t }'
