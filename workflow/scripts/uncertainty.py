"""uncertainty stage: the draws side by side and each quantity's and claim's summary."""
from awjpipe.twoscale.uncertainty import summary_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
summary_stage(sm.input.parts, sm.output.draws, sm.output.summary)
