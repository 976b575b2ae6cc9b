"""flow_resolution stage: the flows and their footprints at two spacings -> flow_resolution.csv."""
from awjpipe.twoscale.sensitivity import resolution_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
pairs = lambda paths: list(zip(paths[::2], paths[1::2]))  # noqa: E731
resolution_stage(pairs(sm.input.coarse), pairs(sm.input.fine), sm.output[0])
