"""track stage: grains from the nozzle through one averaged flow -> tracks.nc."""
from awjpipe.twoscale.stages import track_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
track_stage(sm.input.flow, sm.input.table, sm.params.tracking, sm.output[0],
            sm.params.abrasive_density)
