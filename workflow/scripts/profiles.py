"""profiles stage: one run's pit profiles for one case."""
from pathlib import Path

from awjpipe.analysis.stages import profiles_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
profiles_stage(Path(sm.input.run).parent, sm.params.analysis, *sm.output, sm.wildcards.case)
