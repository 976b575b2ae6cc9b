"""benchmark_table stage: the benchmarks' numbers beside the performance targets."""
from awjpipe.analysis.benchmarks import benchmark_table_stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
data = list(sm.input.data)
benchmark_table_stage(data[0], data[1], data[2] if len(data) > 2 else None, sm.output[0])
