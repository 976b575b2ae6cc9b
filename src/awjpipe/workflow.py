"""The sweep that `snakemake all` runs, derived from the Hydra configs (never listed
in the Snakefile): every point of every case's `hydra.sweeper.params`, for every
seed. A run is identified by a hash of its resolved physics (scene, materials,
numerics, fidelity; not the case name), so physically identical points of
different cases (case A at 1 %, case B at 30 deg and case C) are one run.
"""

import hashlib
import itertools
import json

from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from awjpipe.config.store import register_schemas
from awjpipe.materials.catalog import CONF_DIR

CASES = ("A", "B", "C")


def _compose(overrides, hydra=False):
    register_schemas()
    with initialize_config_dir(str(CONF_DIR), version_base="1.3"):
        return compose("config", list(overrides), return_hydra_config=hydra)


def physics(cfg):
    """The part of a resolved config that decides what a run computes."""
    return {k: cfg[k] for k in ("sph", "scene", "fidelity")}


def run_id(cfg):
    blob = json.dumps(physics(cfg), sort_keys=True, default=str)
    return hashlib.sha1(blob.encode()).hexdigest()[:12]


def plan(fidelity, seeds=(1,)):
    """{"runs": {run_id: resolved config}, "cases": {case: [(run_id, point)]}}."""
    runs, cases = {}, {}
    for case in CASES:
        base = [f"case={case}", f"fidelity={fidelity}"]
        sweep = _compose(base, hydra=True).hydra.sweeper.params or {}
        keys = list(sweep)
        values = [str(sweep[k]).split(",") for k in keys]
        cases[case] = []
        for combo in itertools.product(*values):
            for seed in seeds:
                overrides = base + [f"{k}={v}" for k, v in zip(keys, combo)] + [f"scene.seed={seed}"]
                cfg = OmegaConf.to_container(_compose(overrides), resolve=True)
                rid = run_id(cfg)
                runs.setdefault(rid, cfg)
                point = {"angle_deg": cfg["scene"]["angle"],
                         "concentration": cfg["scene"]["concentration"], "seed": seed}
                cases[case].append((rid, point))
    return {"runs": runs, "cases": cases}
