"""coupled_point stage: the coupled footprint's row of the sensitivity table."""
from awjpipe.twoscale.coupling import point_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
point_stage(sm.input.b, sm.input.c, sm.input.calibration, sm.params.process, sm.params.analysis,
            sm.params.out, int(sm.wildcards.stages))
