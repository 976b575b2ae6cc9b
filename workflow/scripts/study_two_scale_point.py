"""One two-scale study variant: calibration and case B's pits on its settings -> point.json."""
from pathlib import Path

from awjpipe.plan import study_fidelity
from awjpipe.twoscale.study import point_stage, variant_config

sm = snakemake  # noqa: F821 (injected by Snakemake)
cfg = variant_config(study_fidelity(sm.input.study), sm.params.variant)
point_stage(sm.input.table, sm.input.footprints, cfg, Path(sm.output[0]))
