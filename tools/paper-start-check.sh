#!/usr/bin/env bash
# tools/paper-start-check.sh KNUDSEN DIR SCENES BITS_SCENE WORK (make paper-start-check)
#
# The published runs from the paper's start (DIR = results/paper-start) against this binary:
#   bits: BITS_SCENE's replica 0 is run again with the flags of its key (DIR/keys/SCENE.txt, the
#         commit's word left out) and must end in the published state fingerprint, with the
#         published clustering time: the engine and the state's rule make the published runs;
#   data: the table remade from the published runs (knudsen passage, SCENES comma-separated)
#         must be the published one, DIR/passage.json (its scenes; not its provenance).
set -euo pipefail
kn=$1 dir=$2 scenes=$3 scene=$4 work=$5
die() { echo "paper-start-check: $*" >&2; exit 1; }
[ -f "$dir/passage.json" ] || die "no published table $dir/passage.json (make paper-start-publish)"
[ -f "$dir/$scene.json" ] || die "no finished run $dir/$scene.json to re-run"
[ -f "$dir/keys/$scene.txt" ] || die "no key $dir/keys/$scene.txt"
rm -rf "$work" && mkdir -p "$work"

# Bits.
read -r -a flags < <(cut -d' ' -f2- "$dir/keys/$scene.txt" | sed 's/--replicas [0-9]*/--replicas 1/')
"$kn" md --scene "paper/scenes/$scene.json" "${flags[@]}" --quiet --out "$work/again.json"
for key in /replicas/0/fingerprint/end /replicas/0/state/clustering; do
  want=$("$kn" extract --in "$dir/$scene.json" --key "$key")
  got=$("$kn" extract --in "$work/again.json" --key "$key")
  [ "$got" = "$want" ] || die "$scene replica 0: $key is $got with this binary, $want in $dir/$scene.json; the published runs are not this binary's (results/paper-start/README.md)"
done
echo "paper-start-check: $scene replica 0 ends in the published state $("$kn" extract --in "$dir/$scene.json" --key /replicas/0/fingerprint/end), clustering as published"

# Data.
"$kn" passage --dir "$dir" --scenes "$scenes" --out "$work/passage.json" > /dev/null
"$kn" extract --in "$dir/passage.json" --key /scenes > "$work/published.scenes"
"$kn" extract --in "$work/passage.json" --key /scenes > "$work/remade.scenes"
cmp -s "$work/published.scenes" "$work/remade.scenes" \
  || { diff "$work/published.scenes" "$work/remade.scenes" | head -20; die "the table remade from the published runs differs from $dir/passage.json (make paper-start-publish, if the change is meant)"; }
echo "paper-start-check: the table remade from the runs of $scenes is the published one"
