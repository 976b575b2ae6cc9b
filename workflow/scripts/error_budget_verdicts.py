"""error_budget_verdicts stage: each choice's central draw -> error_budget_verdicts.csv."""
from awjpipe.twoscale.error_budget import verdicts_table_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
verdicts_table_stage(dict(zip(sm.params.choices, sm.input.draws, strict=True)), sm.output[0])
