#!/usr/bin/env bash
# tools/limits-check.sh KNUDSEN SWEEP.json SCENES PUBLISHED_DIR POINT WORK (make limits-check)
#
# The published map of a sweep (PUBLISHED_DIR/map.json) against this binary:
#   bits: POINT's first published start is re-run, one replica to the end of its transient
#         (the parameters the map records), and must give the state fingerprint the map holds;
#   data: the map remade from the published points alone (knudsen map --published, every point
#         taken) must be the published one, boundaries and all, and so must the report's numbers
#         (PUBLISHED_DIR/numbers.tex); at the release's own points, the map's k >= 2 fraction
#         (read from the release's run) must be the release's within errors.
set -euo pipefail
kn=$1 sweep=$2 scenes=$3 pub=$4 point=$5 work=$6
die() { echo "limits-check: $*" >&2; exit 1; }
[ -f "$pub/map.json" ] || die "no published map $pub/map.json"
rm -rf "$work" && mkdir -p "$work"
"$kn" sweep --sweep "$sweep" --scenes "$scenes" --dir "$work/sweep" --published "$pub/map.json" > "$work/sweep.txt"
grep -q '^SWEEP_POINTS :=$' "$work/sweep/points.mk" \
  || die "the published map no longer holds every point of $sweep under its key (to run: $(sed -n 's/^SWEEP_POINTS := //p' "$work/sweep/points.mk")); make sweep and publish it again (docs/sweeps.md)"

# Bits.
i=-1
for ((k = 0; ; k++)); do
  name=$("$kn" extract --in "$pub/map.json" --key "/points/$k/name" 2>/dev/null) || break
  [ "$name" = "$point" ] && { i=$k; break; }
done
[ "$i" -ge 0 ] || die "the published map has no point $point"
start=$("$kn" extract --in "$pub/map.json" --key "/points/$i/models_against")
base=/points/$i/starts/$start/bits
want=$("$kn" extract --in "$pub/map.json" --key "$base/fingerprint")
replica=$("$kn" extract --in "$pub/map.json" --key "$base/replica")
flags=()
for p in N L d e T0 init transient seed bin tc observe; do
  flags+=("--$p" "$("$kn" extract --in "$pub/map.json" --key "$base/params/$p")")
done
"$kn" md "${flags[@]}" --replicas 1 --first-replica "$replica" --duration 1 --quiet --out "$work/again.json"
got=$("$kn" extract --in "$work/again.json" --key /replicas/0/fingerprint/transient_end)
[ "$got" = "$want" ] || die "$point ($start, replica $replica): this binary's state at the end of the transient is $got, the published map's $want; the published sweep is not this binary's (docs/sweeps.md)"
echo "limits-check: $point ($start, replica $replica) gives the published state fingerprint $want"

# Data.
"$kn" map --sweep "$sweep" --scenes "$scenes" --dir "$work/sweep" --published "$pub/map.json" \
  --out "$work/map.json" --numbers "$work/numbers.tex"
strip() { "$kn" extract --in "$1" --key /points > "$2.points" && "$kn" extract --in "$1" --key /boundaries > "$2.bounds"; }
strip "$pub/map.json" "$work/published" && strip "$work/map.json" "$work/remade"
cmp -s "$work/published.bounds" "$work/remade.bounds" || die "the boundaries remade from the published points differ from the published ones ($work/remade.bounds, $work/published.bounds)"
cmp -s "$pub/numbers.tex" "$work/numbers.tex" || { diff "$pub/numbers.tex" "$work/numbers.tex" | head -20; die "the report's numbers remade from the published points differ from $pub/numbers.tex"; }
# At the release's own points the packed start is the release's run: the map's k >= 2 fraction
# read from it must be the release's within errors (analysis/limits_map.cpp, release_check).
for ((k = 0; ; k++)); do
  name=$("$kn" extract --in "$work/map.json" --key "/points/$k/name" 2>/dev/null) || break
  agree=$("$kn" extract --in "$work/map.json" --key "/points/$k/starts/cluster/release_check/agree" 2>/dev/null) || continue
  [ "$agree" = true ] || die "$name: the map's k >= 2 fraction from the release's run differs from the release's ($("$kn" extract --in "$work/map.json" --key "/points/$k/starts/cluster/release_check"))"
  echo "limits-check: $name: the map's k >= 2 fraction is the release's within errors"
done
echo "limits-check: the map remade from the $(grep -c . <<< "$(sed -n 's/^SWEEP_TAKEN := //p' "$work/sweep/points.mk" | tr ' ' '\n')") published points gives its boundaries and the report's numbers"
