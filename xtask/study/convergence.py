#!/usr/bin/env python3
"""The convergence study of issue 16: eval's error of the mean over frames
(bias) and its frame-to-frame spread (noise) against probe spacing (cube
cells, `eval --spacing`) and rays per probe, on cornell, two_rooms and the
maze, with both emitter modes on cornell (the others have no emitters).

    python3 xtask/study/convergence.py [--quick] [--scene S ...]
        [--spacings a,b,c] [--updates N] [-- EVAL_FLAGS ...]

Runs the release xtask binary (builds it first) and writes
target/ddgi/convergence.{json,md}. A measurement, not a test: nothing here
asserts. Each row is one `cargo xtask eval --truth` run on the same points
and the same truth."""

import argparse
import json
import pathlib
import re
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
XTASK = ROOT / "target" / "release" / "xtask"

LINE = {
    "rmse": re.compile(r"relative RMSE .*?: ([0-9.]+) \(95%: ([0-9.]+)\.\.([0-9.]+)\)"),
    "bias": re.compile(r"bias .*? ([0-9.]+) \(95%: ([0-9.]+)\.\.([0-9.]+)\), noise .*? ([0-9.]+)"),
    "trace": re.compile(r"trace ([0-9.]+) ms"),
}


# Cube-cell spacings (metres) per scene, coarse to fine, each half the
# last: the middle one is near the sweep's base. The maze's finest (1 m)
# is 4x the 4 m coarsest per axis.
SPACINGS = {
    "cornell": [0.14, 0.07, 0.035],
    "two_rooms": [1.0, 0.5, 0.25],
    "maze": [4.0, 2.0, 1.0],
}


def run_eval(scene, spacing, rays, mode, points, updates, frames, extra):
    args = [
        str(XTASK), "eval", "--scene", scene, "--points", points, "--truth",
        "--spacing", str(spacing), "--rays", str(rays),
        "--emitters", mode, "--updates", str(updates), "--frames", str(frames),
    ] + extra
    started = time.time()
    out = subprocess.run(args, capture_output=True, text=True, check=True)
    err = out.stderr
    rmse = LINE["rmse"].search(err)
    bias = LINE["bias"].search(err)
    trace = LINE["trace"].search(err)
    probes = re.search(r"probes \[(\d+), (\d+), (\d+)\]", err).groups()
    return {
        "scene": scene, "spacing": spacing, "probes": "x".join(probes),
        "rays": rays, "emitters": mode, "flags": " ".join(extra),
        "rmse": float(rmse.group(1)),
        "bias": float(bias.group(1)), "bias_lo": float(bias.group(2)),
        "bias_hi": float(bias.group(3)), "noise": float(bias.group(4)),
        "trace_ms": float(trace.group(1)) if trace else None,
        "seconds": round(time.time() - started, 1),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--scene", action="append")
    ap.add_argument("--modes", default="sampled,seen-by-rays")
    ap.add_argument("--rays", help="rays per probe at the middle spacing, comma-separated")
    ap.add_argument("--out", default="convergence", help="file stem under target/ddgi")
    ap.add_argument("--updates", type=int, default=96, help="updates before the frames (hysteresis lag must settle first)")
    ap.add_argument("--spacings", help="cube-cell spacings in metres, comma-separated (one scene)")
    ap.add_argument("eval_flags", nargs="*", help="after --: passed to every eval run (--relocate, --bias-k k, --backend B, ...)")
    o = ap.parse_args()
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "xtask"], cwd=ROOT, check=True)
    scenes = o.scene or ["cornell", "two_rooms", "maze"]
    rays = [64, 256] if o.quick else [64, 128, 256, 512, 1024]
    if o.rays:
        rays = [int(r) for r in o.rays.split(",")]
    rows = []
    for scene in scenes:
        # Without emissive surfaces the two modes trace the same rays.
        modes = o.modes.split(",") if scene == "cornell" else ["sampled"]
        for mode in modes:
            all_spacings = SPACINGS[scene]
            if o.spacings:
                all_spacings = [float(x) for x in o.spacings.split(",")]
            spacings = all_spacings[:2] if o.quick else all_spacings
            middle = all_spacings[len(all_spacings) // 2]
            runs = [(s, 128) for s in spacings] + [(middle, r) for r in rays if r != 128]
            for s, r in runs:
                row = run_eval(scene, s, r, mode, "surface:64", o.updates, 32, o.eval_flags)
                print(json.dumps(row), flush=True)
                rows.append(row)
    out = ROOT / "target" / "ddgi"
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{o.out}.json").write_text(json.dumps(rows, indent=1))
    md = ["| scene | emitters | flags | spacing m | probes | rays | bias (95%) | noise | RMSE | trace ms |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(
            f"| {r['scene']} | {r['emitters']} | {r['flags'] or '-'} | {r['spacing']} | {r['probes']} | {r['rays']} | "
            f"{r['bias']:.4f} ({r['bias_lo']:.4f}..{r['bias_hi']:.4f}) | {r['noise']:.4f} | "
            f"{r['rmse']:.4f} | {r['trace_ms'] if r['trace_ms'] is not None else '-'} |")
    (out / f"{o.out}.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    sys.exit(main())
