"""Does the removal per impact change with the coating patch? Runs the impact scene
(one grain, fidelity standard) over angles, patch sizes, the patch's boundary (clamped
or absorbing) and seeds, and prints per (angle, boundary, patch) the seed mean of the
rubble ratio with its standard error, and the paired change (same seeds) from the
previous patch of the list.

    python -m benchmarks.validation.patch_size [--angles 30 60 90] [--seeds 1 2 3 4 5]
        [--patches 12x5 24x10 48x20] [--boundaries clamped absorbing] [--spacings 4]
        [--solid updated | total_lagrangian]

Without --solid the solids are the impact scene's (total-Lagrangian, quadratic gradient).
"""

import argparse
import csv
import json
import math
import tempfile
from pathlib import Path

import numpy as np

from awjpipe.cli import run_scene
from awjpipe.config.compose import compose_config
from awjpipe.sph.choices import SOLID_FORMULATIONS

CRITERION = "rubble"


def one_impact(angle, boundary, width, depth, seed, spacings, fidelity, solid=None):
    cfg = compose_config(["scene=impact", f"fidelity={fidelity}", f"scene.angle={angle}",
                          f"scene.boundary={boundary}", f"scene.patch_width={width}",
                          f"scene.patch_depth={depth}", f"scene.seed={seed}",
                          f"fidelity.grain_spacings={spacings}",
                          *([f"sph.solid={solid}"] if solid else [])])
    with tempfile.TemporaryDirectory() as tmp:
        run_scene(cfg, Path(tmp))
        run = json.loads((Path(tmp) / "run.json").read_text())
    return {"angle_deg": angle, "boundary": boundary, "patch_width_d": width,
            "patch_depth_d": depth, "seed": seed, "grain_spacings": spacings,
            "solid": cfg["sph"]["solid"], "tl_gradient": cfg["sph"]["tl_gradient"],
            "ratio": run["removal_ratio"][CRITERION],
            "restitution_normal": run["restitution"]["normal"],
            "particles": run["particles"], "wall_time_s": run["wall_time_s"]}


def summary(rows, patches):
    """Per (angle, boundary, spacings, patch): mean, standard error, and the paired
    relative change of the mean from the previous patch in `patches`."""
    out = []
    keys = sorted({(r["angle_deg"], r["boundary"], r["grain_spacings"]) for r in rows})
    for angle, boundary, spacings in keys:
        previous = None
        for width, depth in patches:
            sel = {r["seed"]: r["ratio"] for r in rows
                   if (r["angle_deg"], r["boundary"], r["grain_spacings"],
                       r["patch_width_d"], r["patch_depth_d"]) ==
                   (angle, boundary, spacings, width, depth)}
            if not sel:
                continue
            values = np.array(list(sel.values()))
            row = {"angle_deg": angle, "boundary": boundary, "grain_spacings": spacings,
                   "patch": f"{width:g}x{depth:g}", "seeds": len(values),
                   "mean": float(values.mean()),
                   "sem": float(values.std(ddof=1) / math.sqrt(len(values)))
                   if len(values) > 1 else math.nan,
                   "change": math.nan, "change_sem": math.nan}
            if previous is not None:
                common = sorted(set(sel) & set(previous))
                diff = np.array([sel[s] - previous[s] for s in common])
                base = np.mean([previous[s] for s in common])
                row["change"] = float(diff.mean() / base)
                if len(diff) > 1:
                    row["change_sem"] = float(diff.std(ddof=1) / math.sqrt(len(diff)) / base)
            previous = sel
            out.append(row)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--angles", type=float, nargs="+", default=[30.0, 60.0, 90.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--patches", nargs="+", default=["12x5", "24x10", "48x20"],
                    help="width x depth in grain diameters, in order of size")
    ap.add_argument("--boundaries", nargs="+", default=["clamped", "absorbing"])
    ap.add_argument("--spacings", type=int, nargs="+", default=[4])
    ap.add_argument("--fidelity", default="standard")
    ap.add_argument("--solid", choices=SOLID_FORMULATIONS, help="default: the scene's")
    ap.add_argument("--out", default="results/benchmarks/patch_size")
    args = ap.parse_args()
    patches = [tuple(float(v) for v in p.split("x")) for p in args.patches]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    total = (len(args.angles) * len(args.boundaries) * len(patches) * len(args.seeds)
             * len(args.spacings))
    for spacings in args.spacings:
        for angle in args.angles:
            for boundary in args.boundaries:
                for width, depth in patches:
                    for seed in args.seeds:
                        rows.append(one_impact(angle, boundary, width, depth, seed, spacings,
                                               args.fidelity, args.solid))
                        print(f"[{len(rows)}/{total}] " + json.dumps(rows[-1]), flush=True)
    means = summary(rows, patches)
    for name, table in (("runs.csv", rows), ("summary.csv", means)):
        with open(out / name, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(table[0]))
            writer.writeheader()
            writer.writerows(table)
    for row in means:
        print(f"{row['angle_deg']:5g} {row['boundary']:9s} {row['grain_spacings']:2d} "
              f"{row['patch']:>6s}  mean {row['mean']:6.3f} +- {row['sem']:5.3f}  "
              f"change {100 * row['change']:+6.1f} % +- {100 * row['change_sem']:4.1f}")


if __name__ == "__main__":
    main()
