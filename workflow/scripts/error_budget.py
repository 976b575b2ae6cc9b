"""error_budget stage: the budget's single impacts -> error_budget.csv (V(alpha)'s changes)."""
from awjpipe.twoscale.error_budget import budget_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
budget_stage(sm.params.points, sm.input.runs, sm.params.settings, sm.output[0])
