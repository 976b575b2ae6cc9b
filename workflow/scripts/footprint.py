"""footprint stage: an AWJ run's grain arrivals (or its jet's tracks) -> footprint.nc."""
from pathlib import Path

from awjpipe.twoscale.stages import footprint_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
footprint_stage(Path(sm.input.run).parent, sm.params.footprint, sm.output[0],
                tracks=sm.input.tracks[0] if sm.input.tracks else None)
