"""The speed-vs-error table (CSV, netCDF) and the reductions each fidelity names."""
import json
from pathlib import Path

from omegaconf import OmegaConf

from awjpipe.analysis.speed_vs_error import table_stage
from awjpipe.plan import study_plan

sm = snakemake  # noqa: F821 (injected by Snakemake)
plan = study_plan(sm.input.study)
reductions = {Path(f).stem: OmegaConf.to_container(OmegaConf.load(f)).get("reductions", {})
              for f in sm.input.fidelities}
out = Path(sm.output.csv).parent
points = [f"{out}/points/{p['run_id']}.json" for p in plan["points"]]
checks = {check: json.loads((out / "verification" / check / "metrics.json").read_text())
          for check in plan["verification"]}
table_stage(plan["points"], plan["study"], points, out, reductions,
            float(sm.params.analysis["depth_threshold"]), checks)
