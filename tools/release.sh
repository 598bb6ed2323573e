#!/usr/bin/env bash
# The paper-fidelity release, results/paper/ (docs/release.md).
#
#   tools/release.sh add KNUDSEN SRC RELEASE RUN...
#     publishes the paper-fidelity MD runs RUN from SRC (a data/ directory of FIDELITY=paper, with
#     its plan/): a run whose every shard is done is merged (knudsen merge, which keeps each shard's
#     own provenance in meta.shards) into RELEASE/data/RUN-paper.json.gz and .csv.gz, and its
#     plan is copied to RELEASE/plan/; a run with some shards done has those published alone, as
#     RELEASE/shards/RUN-shardK-paper.json.gz, with the plan, so that no CPU hour is lost; a later
#     add (on any machine) merges them with the rest. A shard already in RELEASE/shards is
#     taken from there (so that publishing more shards leaves the published bytes alone), the
#     others from SRC.
#     Merging again digests an older binary's full expansion lists (runs/expansion_digest.h).
#   tools/release.sh add-file KNUDSEN SRC RELEASE FILE...
#     publishes other paper-fidelity outputs of SRC (relaxation runs, traces, the MD
#     work-precision series) as RELEASE/data/FILE.gz; md results go through knudsen merge first.
#   tools/release.sh unpack RELEASE DATA
#     writes every published file into DATA, uncompressed (make from-release).
#   tools/release.sh unchanged RELEASE SCENES
#     prints the published runs whose scene file in SCENES is byte for byte the one the release
#     ran (RELEASE/scenes.sha256): those make all takes from the release.
#   tools/release.sh take FILE.gz OUT
#     writes FILE.gz uncompressed into OUT, atomically.
#   tools/release.sh bits KNUDSEN RELEASE RUN REPLICA OUT
#     verify (below), as one word in OUT: "match", or "stale" with one line on stderr naming the
#     release's binary.
#   tools/release.sh verify KNUDSEN RELEASE RUN REPLICA
#     re-runs replica REPLICA of the published run RUN to the end of its transient with KNUDSEN,
#     from the physical parameters in the record (not the scene file, which a user may have
#     edited), and compares the state fingerprint with the published one. Exit 1, naming the
#     release's binary, when they differ: the engine's bits have changed since the release.
# Every published file is listed in RELEASE/MANIFEST.tsv with its SHA-256, size, the binary
# that ran it, its CPU seconds, the date it was published and the machine.
# gzip -n: no name or time stamp in the archive, so the same data give the same bytes.
set -euo pipefail

die() {
  echo "release: $*" >&2
  exit 2
}

# gunzip_to FILE FILE.gz
gunzip_to() { gzip -dc "$2" > "$1"; }

unchanged() {
  local rel=$1 scenes=$2
  [ -f "$rel/scenes.sha256" ] || return 0
  while read -r sum name; do
    local run=${name%.json}
    [ -f "$rel/data/$run-paper.json.gz" ] && [ -f "$scenes/$name" ] || continue
    [ "$(sha256sum < "$scenes/$name" | cut -d' ' -f1)" = "$sum" ] && echo "$run"
  done < "$rel/scenes.sha256"
}

take() {
  gunzip_to "$2.tmp" "$1" && mv "$2.tmp" "$2"
}

bits() {
  local kn=$1 rel=$2 run=$3 replica=$4 out=$5 tmp version rc=0
  tmp=$(mktemp -d)
  gunzip_to "$tmp/run.json" "$rel/data/$run-paper.json.gz"
  version=$("$kn" extract --in "$tmp/run.json" --key /meta/version)
  (verify "$kn" "$rel" "$run" "$replica") > "$tmp/log" 2>&1 || rc=$?
  case $rc in
    0) echo match > "$out.tmp" ;;
    1)
      echo "release: this build no longer makes the release's bits ($run replica $replica, as $version" \
        "published it); the published results are used all the same, and the report says so" >&2
      echo stale > "$out.tmp"
      ;;
    *)
      cat "$tmp/log" >&2
      rm -rf "$tmp"
      exit 2
      ;;
  esac
  rm -rf "$tmp"
  mv "$out.tmp" "$out"
}

machine() {
  local model
  model=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2> /dev/null || true)
  echo "$(uname -m) ${model:-unknown processor}, $(nproc) cores"
}

# manifest KNUDSEN RELEASE FILE.gz: (re)writes the line of FILE in RELEASE/MANIFEST.tsv.
manifest() {
  local kn=$1 rel=$2 f=$3 tmp version cpu name
  name=${f#"$rel"/}
  tmp=$(mktemp)
  gzip -dc "$f" > "$tmp"
  version=$("$kn" extract --in "$tmp" --key /meta/version 2> /dev/null || echo -)
  cpu=$("$kn" extract --in "$tmp" --key /meta/cpu_seconds 2> /dev/null || echo -)
  rm -f "$tmp"
  local m=$rel/MANIFEST.tsv
  [ -f "$m" ] || printf 'file\tsha256\tbytes\tversion\tcpu_seconds\tpublished\tmachine\n' > "$m"
  { head -1 "$m"; tail -n +2 "$m" | awk -F'\t' -v n="$name" '$1 != n'
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$(sha256sum "$f" | cut -d' ' -f1)" \
      "$(stat -c %s "$f")" "$version" "$cpu" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(machine)"
  } | { read -r header; echo "$header"; sort; } > "$m.new"
  mv "$m.new" "$m"
}

unlist() {
  local rel=$1 name=$2 m=$1/MANIFEST.tsv
  [ -f "$m" ] || return 0
  awk -F'\t' -v n="$name" '$1 != n' "$m" > "$m.new" && mv "$m.new" "$m"
}

# The shards of a run in its plan (none: the run is one md run).
shards_of() {
  local plan=$1 run=$2
  sed -n "s/^PLAN_SHARDS_$run := //p" "$plan"
}

add() {
  local kn=$1 src=$2 rel=$3
  shift 3
  mkdir -p "$rel/data" "$rel/shards" "$rel/plan"
  local tmpdir
  tmpdir=$(mktemp -d)
  trap 'rm -rf "$tmpdir"' RETURN
  for run in "$@"; do
    local plan=$src/plan/$run-paper.mk
    [ -f "$plan" ] || plan=$rel/plan/$run-paper.mk
    [ -f "$plan" ] || die "no plan of $run in $src/plan or $rel/plan (run make plan FIDELITY=paper)"
    local shards inputs=() done_=() missing=()
    shards=$(shards_of "$plan" "$run")
    if [ "$(wc -w <<< "$shards")" -le 1 ]; then
      [ -f "$src/$run-paper.json" ] || { echo "release: $run: not run yet ($src/$run-paper.json)"; continue; }
      inputs=("$src/$run-paper.json")
    else
      for k in $shards; do
        local s=$src/$run-shard$k-paper.json g=$rel/shards/$run-shard$k-paper.json.gz
        if [ -f "$g" ]; then
          gunzip_to "$tmpdir/$run-shard$k-paper.json" "$g"
          inputs+=("$tmpdir/$run-shard$k-paper.json")
        elif [ -f "$s" ]; then
          inputs+=("$s")
          done_+=("$k")
        else
          missing+=("$k")
        fi
      done
    fi
    if [ ${#missing[@]} -gt 0 ]; then
      for k in "${done_[@]}"; do
        local g=$rel/shards/$run-shard$k-paper.json.gz
        "$kn" merge "$src/$run-shard$k-paper.json" --out "$tmpdir/one.json"
        gzip -n -9 -c "$tmpdir/one.json" > "$g"
        manifest "$kn" "$rel" "$g"
      done
      [ "$plan" = "$rel/plan/$run-paper.mk" ] || cp "$plan" "$rel/plan/$run-paper.mk"
      echo "release: $run: shards ${missing[*]} of $(wc -w <<< "$shards") still to run; published the others"
      continue
    fi
    "$kn" merge "${inputs[@]}" --out "$tmpdir/$run-paper.json" --csv "$tmpdir/$run-paper.csv"
    for x in json csv; do
      gzip -n -9 -c "$tmpdir/$run-paper.$x" > "$rel/data/$run-paper.$x.gz"
      manifest "$kn" "$rel" "$rel/data/$run-paper.$x.gz"
    done
    [ "$plan" = "$rel/plan/$run-paper.mk" ] || cp "$plan" "$rel/plan/$run-paper.mk"
    for k in $shards; do
      rm -f "$rel/shards/$run-shard$k-paper.json.gz"
      unlist "$rel" "shards/$run-shard$k-paper.json.gz"
    done
    echo "release: $run: merged from ${#inputs[@]} shard(s) into $rel/data/$run-paper.json.gz"
  done
}

add_file() {
  local kn=$1 src=$2 rel=$3
  shift 3
  mkdir -p "$rel/data"
  local tmp
  tmp=$(mktemp)
  for f in "$@"; do
    [ -f "$src/$f" ] || die "no file $src/$f"
    if [ "$("$kn" extract --in "$src/$f" --key /meta/command 2> /dev/null || true)" = md ]; then
      "$kn" merge "$src/$f" --out "$tmp"
      gzip -n -9 -c "$tmp" > "$rel/data/$f.gz"
    else
      gzip -n -9 -c "$src/$f" > "$rel/data/$f.gz"
    fi
    manifest "$kn" "$rel" "$rel/data/$f.gz"
  done
  rm -f "$tmp"
}

unpack() {
  local rel=$1 data=$2
  mkdir -p "$data"
  for g in "$rel"/data/*.gz; do
    [ -f "$g" ] || continue
    take "$g" "$data/$(basename "${g%.gz}")"
  done
}

verify() {
  local kn=$1 rel=$2 run=$3 replica=$4
  local g=$rel/data/$run-paper.json.gz
  [ -f "$g" ] || die "no published run $run ($g)"
  local tmpdir
  tmpdir=$(mktemp -d)
  trap 'rm -rf "$tmpdir"' RETURN
  gunzip_to "$tmpdir/release.json" "$g"
  local r=$tmpdir/release.json x version i=-1 k
  version=$("$kn" extract --in "$r" --key /meta/version)
  # The record of the replica: its position in the list, where merged runs keep it, else found.
  local n
  n=$("$kn" extract --in "$r" --key /meta/replica_count)
  if [ "$replica" -lt "$n" ] && [ "$("$kn" extract --in "$r" --key "/replicas/$replica/index")" = "$replica" ]; then
    i=$replica
  else
    for ((k = 0; k < n; k++)); do
      if [ "$("$kn" extract --in "$r" --key "/replicas/$k/index")" = "$replica" ]; then i=$k; fi
    done
  fi
  [ "$i" -ge 0 ] || die "$run has no replica $replica"
  local want
  want=$("$kn" extract --in "$r" --key "/replicas/$i/fingerprint/transient_end")
  local flags=()
  for p in N L d e T0 init transient seed bin tc observe; do
    x=$("$kn" extract --in "$r" --key "/meta/params/$p")
    flags+=("--$p" "$x")
  done
  # Only a fingerprint that differs says "stale" (exit 1); a re-run that fails is an error.
  "$kn" md "${flags[@]}" --replicas 1 --first-replica "$replica" --duration 1 --quiet \
    --out "$tmpdir/again.json" || die "the re-run of $run replica $replica by $kn failed"
  local got
  got=$("$kn" extract --in "$tmpdir/again.json" --key /replicas/0/fingerprint/transient_end)
  local mine
  mine=$("$kn" extract --in "$tmpdir/again.json" --key /meta/version)
  if [ "$got" != "$want" ]; then
    echo "release: $run replica $replica re-run to the end of its transient by $mine gives the state" \
      "fingerprint $got, the release ($version) has $want: the engine's bits have changed since the" \
      "release's binary; re-run the release (make FIDELITY=paper md-data, then tools/release.sh add)" >&2
    exit 1
  fi
  echo "release: $run replica $replica re-run to the end of its transient ($("$kn" extract --in "$r" \
    --key /meta/params/transient) t0) by $mine: state fingerprint $got, as published by $version"
}

[ $# -ge 1 ] || die "usage: tools/release.sh add|add-file|unpack|verify|unchanged|take|bits ..."
cmd=$1
shift
case $cmd in
  add) [ $# -ge 4 ] || die "usage: add KNUDSEN SRC RELEASE RUN..."; add "$@" ;;
  add-file) [ $# -ge 4 ] || die "usage: add-file KNUDSEN SRC RELEASE FILE..."; add_file "$@" ;;
  unpack) [ $# -eq 2 ] || die "usage: unpack RELEASE DATA"; unpack "$@" ;;
  verify) [ $# -eq 4 ] || die "usage: verify KNUDSEN RELEASE RUN REPLICA"; verify "$@" ;;
  unchanged) [ $# -eq 2 ] || die "usage: unchanged RELEASE SCENES"; unchanged "$@" ;;
  take) [ $# -eq 2 ] || die "usage: take FILE.gz OUT"; take "$@" ;;
  bits) [ $# -eq 5 ] || die "usage: bits KNUDSEN RELEASE RUN REPLICA OUT"; bits "$@" ;;
  *) die "unknown command $cmd (add, add-file, unpack, verify, unchanged, take, bits)" ;;
esac
