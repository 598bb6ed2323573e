#!/usr/bin/env bash
# The shard plan of the pipeline's MD runs (paper/shards.mk; docs/cluster.md).
#
#   tools/shard-plan.sh calibrate KNUDSEN SCENE CALIBRATION.json
#     runs the calibration of a scene (below).
#   tools/shard-plan.sh plan KNUDSEN STEM SCENE CALIBRATION.json MODE VALUE HOURS OUT.mk
#     writes the plan of one run as a makefile fragment. MODE scale: every replica averages the
#     scene's duration times VALUE, with the scene's replicas. MODE cut, VALUE "S,K": the scene's
#     total times S in at most K replicas, each longer by the scene's replicas over K where it has
#     more. Both are md's own arithmetic (md --duration-scale S [--replicas-at-most K]), asked of
#     the binary by knudsen md-plan. MODE total: VALUE t0 in all, split
#     over the scene's replicas or, where one replica would need more than HOURS of CPU, over as
#     many replicas as keep each within it. The replicas are then grouped into as few shards as
#     keep each within HOURS, as evenly as possible.
#   tools/shard-plan.sh report CORES PLAN.mk...
#     prints every shard with its estimated CPU time, the total and the wall time on CORES cores.
#
# The CPU a replica needs comes from one short md run of the scene, one replica with its seed, on
# this machine and binary (the calibration): the scene's transient followed by 2% of its averaging
# time, longer where that is under 2 CPU seconds (so that the fixed cost of the 1024 batches and
# of the output is small beside the events). The run reports the CPU of its transient apart
# (meta.cpu_seconds_transient), the cost of starting a replica, and the rest gives the collisions
# per t0 and per CPU second of the steady state. (A difference of two runs would carry the
# scatter of two transients' CPU, which at N = 187 is larger than the averaging measured.)
# An event-driven run costs about the same per collision, so a replica averaging D t0 needs
# CPU(transient) + D * (collisions per t0) / (collisions per CPU second).
set -euo pipefail

die() {
  echo "shard-plan: $*" >&2
  exit 2
}

calibrate() {
  local kn=$1 scene=$2 cal=$3
  local md=("$kn" md --scene "$scene" --replicas 1 --quiet)
  local duration
  duration=$(awk -v d="$("$kn" extract --in "$scene" --key /duration)" 'BEGIN { printf "%.6g", 0.02 * d }')
  for _ in 1 2 3 4 5 6; do
    # One x_CM sample: a calibration at many times a scene's length would otherwise store a long
    # trace that the scene's own run does not.
    "${md[@]}" --duration "$duration" --trace-every "$duration" --out "$cal"
    duration=$(awk -v d="$duration" -v a="$("$kn" extract --in "$cal" --key /meta/cpu_seconds_transient)" \
      -v b="$("$kn" extract --in "$cal" --key /meta/cpu_seconds)" \
      'BEGIN { w = b - a; if (w >= 2) exit 1; printf "%.6g", d * (w > 0.01 ? 3 / w : 300) }') || break
  done
}

plan() {
  local kn=$1 stem=$2 scene=$3 cal=$4 mode=$5 value=$6 hours=$7 out=$8
  local replicas=1
  if grep -q '"replicas"' "$scene"; then replicas=$("$kn" extract --in "$scene" --key /replicas); fi
  local start_cpu cpu collisions averaged
  start_cpu=$("$kn" extract --in "$cal" --key /meta/cpu_seconds_transient)
  cpu=$("$kn" extract --in "$cal" --key /meta/cpu_seconds)
  collisions=$("$kn" extract --in "$cal" --key /meta/collisions)
  averaged=$("$kn" extract --in "$cal" --key /meta/averaged_time_t0)
  # The replicas and the averaging time of each that md runs at a scale or a cut.
  local md_plan="" md_replicas="" md_duration=""
  case "$mode" in
    scale) md_plan=$("$kn" md-plan --scene "$scene" --duration-scale "$value") || exit 2 ;;
    cut) md_plan=$("$kn" md-plan --scene "$scene" --duration-scale "${value%%,*}" \
      --replicas-at-most "${value#*,}") || exit 2 ;;
  esac
  md_replicas=$(sed -n 's/^replicas //p' <<< "$md_plan")
  md_duration=$(sed -n 's/^duration //p' <<< "$md_plan")
  awk -v stem="$stem" -v cal="$cal" -v mode="$mode" -v value="$value" -v hours="$hours" \
    -v rs="$replicas" -v start_cpu="$start_cpu" -v cpu="$cpu" -v coll="$collisions" \
    -v averaged="$averaged" -v md_replicas="$md_replicas" -v md_duration="$md_duration" '
    function ceil(v) { return v == int(v) ? v : int(v) + 1 }
    BEGIN {
      if (!(cpu > start_cpu && coll > 0 && averaged > 0))
        { printf "shard-plan: the calibration of %s measured no averaging work (%s: %s s, %s collisions)\n", stem, cal, cpu - start_cpu, coll > "/dev/stderr"; exit 2 }
      rate = coll / (cpu - start_cpu)    # collisions per CPU second while averaging
      per_t0 = coll / averaged           # collisions per t0 while averaging
      budget = hours * 3600              # CPU seconds of one shard
      if (mode == "total") {
        if (!(budget > start_cpu))
          { printf "shard-plan: SHARD_HOURS=%s is less than the CPU of one transient of %s (%.3g s)\n", hours, stem, start_cpu > "/dev/stderr"; exit 2 }
        R = ceil(per_t0 * value / rate / (budget - start_cpu))
        if (R < rs) R = rs
        D = value / R
      } else {
        R = md_replicas + 0
        D = md_duration + 0
      }
      if (R > 4096) { printf "shard-plan: %s would need %d replicas (at most 4096): raise SHARD_HOURS\n", stem, R > "/dev/stderr"; exit 2 }
      c = start_cpu + per_t0 * D / rate   # CPU seconds of one replica
      m = int(hours * 3600 / c)
      if (m < 1) m = 1
      if (m > R) m = R
      S = ceil(R / m)
      base = int(R / S); extra = R - base * S
      printf "# The shard plan of %s, written by tools/shard-plan.sh from its calibration %s\n", stem, cal
      printf "# (transient %.3g CPU s; then %.4g collisions per t0, %.4g collisions per CPU second).\n", start_cpu, per_t0, rate
      printf "PLAN_REPLICAS_%s := %d\n", stem, R
      printf "PLAN_DURATION_%s := %.12g\n", stem, D
      shards = ""; first = 0
      for (k = 0; k < S; ++k) {
        n = base + (k < extra ? 1 : 0)
        shards = shards (k ? " " : "") k
        # One shard with the scene own replicas needs no replica flags.
        if (S == 1 && n == rs) flags = ""
        else if (S == 1) flags = "--replicas " n
        else flags = "--replicas " n " --first-replica " first
        printf "PLAN_FLAGS_%s_%d := %s\n", stem, k, flags
        printf "PLAN_CPU_%s_%d := %.0f\n", stem, k, n * c + 0.5
        printf "#shard %s %d %d %d %.6g\n", stem, k, first, n, n * c
        first += n
      }
      printf "PLAN_SHARDS_%s := %s\n", stem, shards
      printf "#run %s %d %.6g %d %.6g\n", stem, R, D, S, R * c
    }' > "$out.tmp" || { rm -f "$out.tmp"; exit 2; }
  mv "$out.tmp" "$out"
}

report() {
  local cores=$1
  shift
  [[ $cores =~ ^[1-9][0-9]*$ ]] || die "CORES must be a positive integer (got '$cores')"
  cat "$@" | awk -v cores="$cores" '
    $1 == "#run" { runs[++nr] = $2; R[$2] = $3; D[$2] = $4; S[$2] = $5; cpu[$2] = $6 }
    $1 == "#shard" { ns++; skey[ns] = $2; sk[ns] = $3; sfirst[ns] = $4; sn[ns] = $5; scpu[ns] = $6 }
    END {
      printf "%-22s %8s %12s %7s %12s\n", "run", "replicas", "t0/replica", "shards", "CPU hours"
      for (i = 1; i <= nr; ++i) {
        r = runs[i]
        printf "%-22s %8d %12.4g %7d %12.3f\n", r, R[r], D[r], S[r], cpu[r] / 3600
        total += cpu[r]
      }
      print ""
      printf "%-30s %10s %12s\n", "shard", "replicas", "CPU hours"
      for (i = 1; i <= ns; ++i) {
        name = S[skey[i]] > 1 ? skey[i] "-shard" sk[i] : skey[i]
        printf "%-30s %4d-%-5d %12.3f\n", name, sfirst[i], sfirst[i] + sn[i] - 1, scpu[i] / 3600
        if (scpu[i] > longest) longest = scpu[i]
      }
      # The wall time on cores: longest shards first, each to the least loaded core.
      for (i = 1; i <= ns; ++i) order[i] = i
      for (i = 2; i <= ns; ++i)
        for (j = i; j > 1 && scpu[order[j]] > scpu[order[j - 1]]; --j)
          { t = order[j]; order[j] = order[j - 1]; order[j - 1] = t }
      for (k = 1; k <= cores; ++k) load[k] = 0
      for (i = 1; i <= ns; ++i) {
        best = 1
        for (k = 2; k <= cores; ++k) if (load[k] < load[best]) best = k
        load[best] += scpu[order[i]]
      }
      wall = 0
      for (k = 1; k <= cores; ++k) if (load[k] > wall) wall = load[k]
      print ""
      printf "total: %d runs in %d shards, %.2f CPU hours (longest shard %.2f h)\n", nr, ns, total / 3600, longest / 3600
      printf "wall time on %d cores: %.2f h for the MD shards (longest first, each to the least loaded core; queue waits, merges, models, figures and the report not included)\n", cores, wall / 3600
    }'
}

case "${1:-}" in
  calibrate)
    shift
    [[ $# -eq 3 ]] || die "usage: tools/shard-plan.sh calibrate KNUDSEN SCENE CALIBRATION.json"
    calibrate "$@"
    ;;
  plan)
    shift
    [[ $# -eq 8 ]] || die "usage: tools/shard-plan.sh plan KNUDSEN STEM SCENE CALIBRATION.json MODE VALUE HOURS OUT.mk"
    [[ $5 == scale || $5 == cut || $5 == total ]] || die "MODE must be scale, cut or total (got '$5')"
    awk -v h="$7" 'BEGIN { exit !(h + 0 > 0) }' || die "SHARD_HOURS must be a number > 0 (got '$7')"
    plan "$@"
    ;;
  report)
    shift
    [[ $# -ge 2 ]] || die "usage: tools/shard-plan.sh report CORES PLAN.mk..."
    report "$@"
    ;;
  *) die "usage: tools/shard-plan.sh calibrate|plan|report ... (see the comment at its top)" ;;
esac
