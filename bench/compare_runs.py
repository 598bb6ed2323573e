#!/usr/bin/env python3
"""Compares two `knudsen md` results number by number: every profile column and every summary,
the meta data's timings and version left out. For each array it gives the largest difference
relative to the array's largest magnitude (a value near zero in a column of large ones, such as
u in the cluster, is compared at the column's scale), for each scalar its relative difference.
Usage: bench/compare_runs.py OLD.json NEW.json [--tolerance T]   exit 1 if anything exceeds T."""
import json
import sys

SKIP = {"argv", "version", "cpu_seconds", "cpu_seconds_transient", "wall_seconds",
        "collisions_per_cpu_second", "collisions_per_second", "command", "out"}


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in SKIP:
                continue
            if k not in a or k not in b:
                out.append((path + "/" + k, float("inf")))
                continue
            walk(a[k], b[k], path + "/" + k, out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append((path, float("inf")))
        elif a and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in a + b):
            scale = max(abs(x) for x in a + b)
            d = max(abs(x - y) for x, y in zip(a, b))
            out.append((path, 0.0 if d == 0 else d / scale))
        else:
            for i, (x, y) in enumerate(zip(a, b)):
                walk(x, y, f"{path}[{i}]", out)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        d = abs(a - b)
        out.append((path, 0.0 if d == 0 else d / max(abs(a), abs(b))))
    elif a != b:
        out.append((path, float("inf")))


def main():
    args = sys.argv[1:]
    tol = 1e-9
    if "--tolerance" in args:
        i = args.index("--tolerance")
        tol = float(args[i + 1])
        del args[i:i + 2]
    old, new = (json.load(open(p)) for p in args)
    out = []
    walk(old, new, "", out)
    differing = [(p, d) for p, d in out if d > 0]
    worst = max(differing, key=lambda x: x[1]) if differing else ("", 0.0)
    print(f"{len(out)} numbers or arrays compared, {len(out) - len(differing)} identical, "
          f"largest relative difference {worst[1]:.3g} ({worst[0]})")
    bad = [(p, d) for p, d in out if d > tol]
    for p, d in bad:
        print(f"  beyond {tol:g}: {p} {d:.3g}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
