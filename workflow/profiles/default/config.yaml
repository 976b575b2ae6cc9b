# Resources and parallelism only; physics lives in conf/.
cores: 2
resources:
  mem_mb: 20000
printshellcmds: true
rerun-incomplete: true
# Snakemake's default, 100/1s, wakes its scheduler every second to choose among the
# ready jobs even while both cores are busy: that took 21-24 s of CPU in a 2 min test
# DAG and 10 min in a 32 min `snakemake all`, taken from the SPH runs. A finished job
# still wakes it at once; the cost is up to 10 s of waiting at the end (docs/performance.md).
max-jobs-per-timespan: 1000/10s
