# Defaults of `snakemake all`; override any with --config KEY=VALUE.
# Checked against workflow/schemas/config.schema.yaml.
fidelity: standard        # conf/fidelity/<name>.yaml: test, draft, standard, fine, paper
seeds: "1"                # comma-separated seeds of every case point (ensembles: 1,2,3)
verification: all         # verification scenes, comma-separated, or all (awjpipe.scene_registry)
out: results              # where outputs go
awj_overrides: ""         # Hydra overrides of every AWJ run, space-separated (fidelity.duration=4e-6)
job_runtime_min: 0        # SITE: a cluster's time limit per job [min]; longer SPH runs continue in more jobs (0: none)
job_stop_margin_s: auto   # SITE: how long before a job's limit a run checkpoints [s]; auto: 5 min, a quarter of a limit under 20 min
study: conf/study/speed_vs_error.yaml   # the ladders of `snakemake speed_vs_error`
benchmarks: full          # `snakemake benchmarks`: full (10-16 min, PySPH too) or quick
