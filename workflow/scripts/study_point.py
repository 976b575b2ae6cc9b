"""One speed-vs-error variant's point.json (cost and pit metrics) from its run directory."""
from awjpipe.analysis.speed_vs_error import point_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
point_stage(sm.input.rundir, sm.params.analysis, sm.output.point, sm.output.profiles)
