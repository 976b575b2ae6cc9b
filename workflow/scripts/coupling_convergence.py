"""coupling_convergence stage: case B's pits under k and 2k coupling stages."""
from awjpipe.twoscale.coupling import convergence_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
convergence_stage(sm.input.coarse, sm.input.fine, sm.output[0])
