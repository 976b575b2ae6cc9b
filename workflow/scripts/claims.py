"""The paper's conclusions with verdicts computed from the data."""
from awjpipe.analysis.claims import evaluate, write_claims

sm = snakemake  # noqa: F821 (injected by Snakemake)
write_claims(evaluate(sm.input.a, sm.input.b, sm.input.c, sm.input.fit), sm.output.csv,
             sm.output.rst)
