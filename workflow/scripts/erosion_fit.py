"""erosion_fit stage: rate vs angle, Zeng-Kim C, depth vs V_z (of one model's criterion)."""
from awjpipe.analysis.stages import erosion_fit_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
erosion_fit_stage(sm.input.profiles, sm.params.analysis, *sm.output,
                  sm.params.get("criterion", "physical"))
