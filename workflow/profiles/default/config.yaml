# Resources and parallelism only; physics lives in conf/.
cores: 2
resources:
  mem_mb: 20000
printshellcmds: true
rerun-incomplete: true
