"""scale stage: a case's runs side by side, at simulation and experiment scale."""
from awjpipe.analysis.stages import case_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
case_stage(sm.wildcards.case, sm.input.profiles, *sm.output)
