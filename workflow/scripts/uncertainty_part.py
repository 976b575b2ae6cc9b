"""uncertainty_part stage: one job's bootstrap draws of the two-scale chain."""
from awjpipe.twoscale.uncertainty import part_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
p = sm.params
part_stage(int(sm.wildcards.part), p.draws, sm.input.table, sm.input.footprints,
           sm.input.calibration, p.process, p.fidelity, p.analysis, p.case_runs, sm.output[0])
