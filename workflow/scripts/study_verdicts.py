"""One two-scale study variant's pits and verdicts: the uncertainty chain's central draw
(no resampling, eta calibrated on the variant's impact table) -> verdicts.csv."""
from awjpipe.twoscale.study import variant_config
from awjpipe.twoscale.uncertainty import part_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
cfg = variant_config(sm.params.fidelity, sm.params.variant)
cells = {k: cfg["fidelity"][k] for k in ("process_dx", "process_dx_3d")}
part_stage(0, 0, sm.input.table, sm.input.footprints, sm.input.calibration, cfg["process"],
           cells, cfg["analysis"], sm.params.case_runs, sm.output[0])
