"""footprint_variant stage: the two-scale chain under one footprint of process.sensitivity."""
from awjpipe.twoscale.sensitivity import variant_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
p = sm.params
variant_stage(sm.wildcards.variant, p.overrides, p.process, p.fidelity, p.analysis,
              sm.input.table, {float(k): v for k, v in p.flows.items()}, p.case_runs, p.out)
