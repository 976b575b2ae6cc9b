"""evolve stage: one case point's two-scale pit at the experiment's times."""
from awjpipe.twoscale.pits import evolve_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
evolve_stage(sm.input.footprint, sm.input.table, sm.input.calibration, sm.params.process,
             sm.params.fidelity, sm.params.analysis, sm.wildcards.case, *sm.output[:2])
