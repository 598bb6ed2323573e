#!/usr/bin/env bash
# tools/publish-sweep.sh NAME [KNUDSEN]: publishes the map of the sweep paper/sweeps/NAME.json, made
# by `make sweep SWEEP=NAME`, into results/NAME/ (docs/sweeps.md): map.json (every point marked as
# taken from it, made from the runs in data/sweeps/NAME/runs/), numbers.tex (the report's numbers from it, as limits-check remakes them),
# sweep.json (the file it was run from) and MANIFEST (per point: its key, state, the binaries of
# its runs and their CPU; the checksum of map.json).
set -euo pipefail
name=$1 kn=${2:-build/knudsen}
dir=data/sweeps/$name out=results/$name
[ -f "$dir/map.json" ] || { echo "publish-sweep: no $dir/map.json (make sweep SWEEP=$name first)" >&2; exit 2; }
mkdir -p "$out"
cp "paper/sweeps/$name.json" "$out/sweep.json"
# The map from this tree's runs alone (make sweep's takes the points already published).
"$kn" map --sweep "paper/sweeps/$name.json" --dir "$dir" --out "$out/map.json.new"
"$kn" map --sweep "paper/sweeps/$name.json" --dir "$dir" --published "$out/map.json.new" \
  --out "$out/map.json" --numbers "$out/numbers.tex"
rm -f "$out/map.json.new"
python3 - "$out" <<'PY'
import hashlib, json, sys
out = sys.argv[1]
m = json.load(open(f"{out}/map.json"))
lines = [f"# {m['sweep']}: {len(m['points'])} points; map.json sha256 "
         + hashlib.sha256(open(f"{out}/map.json", "rb").read()).hexdigest(),
         "# point key state cpu_seconds binaries"]
for p in m["points"]:
    cpu, versions = 0.0, set()
    for s in p.get("starts", {}).values():
        cpu += s.get("cpu_seconds_with_pilot_and_relaxation", 0) or 0
        versions.update(s.get("versions", []))
    lines.append(f"{p['name']} {p['key']} {p['state'].replace(' ', '_')} {cpu:.1f} {','.join(sorted(versions)) or '-'}")
open(f"{out}/MANIFEST", "w").write("\n".join(lines) + "\n")
PY
echo "publish-sweep: $out/ (commit it; make limits-check checks it)"
