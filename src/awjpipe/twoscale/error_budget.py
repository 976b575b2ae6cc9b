"""V(alpha)'s error budget: how far each numerical choice of the impact library (the
patch, the grain's resolution, the solid formulation: a two-scale study variant each)
moves the removal per grain impact, and what it does to the pits and the verdicts.

- `budget_stage`: the budget's single impacts (plan.error_budget_plan) -> error_budget.csv,
  one row per angle: the default's seed mean of the removal ratio (removed area over
  the grain's cross-section, the library's criterion), the standard error of that
  mean, and per choice the paired change of the mean (the same seeds under both) with
  the standard error of the paired differences, both relative to the default's mean.
- `verdicts_table_stage`: each choice's central draw of the two-scale chain
  (uncertainty.part_stage, draw 0: eta calibrated on that library, no resampling) ->
  error_budget_verdicts.csv, one row per choice: eta, case B's final depths, each
  claim's verdict, and the claims whose verdict differs from the default's.
"""

import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from awjpipe.io.datasets import InputError
from awjpipe.io.atomic import atomic_path

HOLDS = "holds: "
CASE_B_DEPTH = re.compile(r"^B_(?P<angle>[0-9.]+)deg_c[0-9.e-]+_max_depth_m$")


def removal_ratio(run_json, criterion):
    """A single impact's removal ratio under `criterion`, from its run.json."""
    run = json.loads(Path(run_json).read_text())
    ratio = (run.get("removal_ratio") or {}).get(criterion)
    if ratio is None:
        raise InputError(f"{run_json}: has no removal_ratio.{criterion} (not an impact run, or "
                         "made by an older awjpipe)")
    return float(ratio)


def budget_table(values, settings):
    """The budget from `values`: {(choice, angle_deg, seed): removal ratio}."""
    seeds = settings["seeds"]
    rows = []
    for angle in sorted({a for _, a, _ in values}):
        default = np.array([values[("default", angle, s)] for s in seeds])
        mean = default.mean()
        row = {"angle_deg": angle, "speed_m_s": settings["speed_m_s"], "seeds": len(seeds),
               "removal_ratio_mean": mean,
               "seeds_sem_pct": 100 * default.std(ddof=1) / math.sqrt(len(seeds)) / mean}
        for choice in settings["choices"]:
            diff = np.array([values[(choice, angle, s)] for s in seeds]) - default
            row[f"{choice}_change_pct"] = 100 * diff.mean() / mean
            row[f"{choice}_change_sem_pct"] = 100 * diff.std(ddof=1) / math.sqrt(len(seeds)) / mean
        rows.append(row)
    return pd.DataFrame(rows)


def budget_stage(points, run_jsons, settings, csv_path):
    """error_budget.csv from the budget's points and their runs' run.json (in order)."""
    values = {(p["choice"], p["angle_deg"], p["seed"]): removal_ratio(path, settings["criterion"])
              for p, path in zip(points, run_jsons, strict=True)}
    table = budget_table(values, settings)
    with atomic_path(csv_path) as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")
    return table


def verdicts_table(rows, default="default"):
    """One row per choice from each choice's central-draw row ({choice: row}): eta,
    case B's final depth per angle [um], how many claims hold, each claim's verdict, and
    the claims whose verdict differs from `default`'s."""
    base = rows[default]
    claims = [c for c in base.index if c.startswith(HOLDS)]
    out = []
    for choice, row in rows.items():
        item = {"choice": choice, "eta": float(row["eta"])}
        depths = {float(m["angle"]): 1e6 * float(row[c])
                  for c in row.index if (m := CASE_B_DEPTH.match(c))}
        item.update({f"B_{angle:g}deg_depth_um": depths[angle] for angle in sorted(depths)})
        held = [c for c in claims if bool(row[c])]
        item["claims_held"] = f"{len(held)} of {len(claims)}"
        item["turned"] = "; ".join(c[len(HOLDS):] for c in claims if bool(row[c]) != bool(base[c]))
        item.update({c[len(HOLDS):]: "holds" if bool(row[c]) else "does not hold" for c in claims})
        out.append(item)
    return pd.DataFrame(out)


def verdicts_table_stage(choice_csvs, csv_path):
    """error_budget_verdicts.csv from {choice: the central draw's CSV}; "default" first."""
    rows = {}
    for choice, path in choice_csvs.items():
        if not Path(path).is_file():
            raise InputError(f"{path}: missing")
        rows[choice] = pd.read_csv(path).iloc[0]
    table = verdicts_table(rows)
    with atomic_path(csv_path) as tmp:   # eta in full: the default's is the pipeline's own
        table.to_csv(tmp, index=False)
    return table
