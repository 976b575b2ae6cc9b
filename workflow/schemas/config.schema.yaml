$schema: "https://json-schema.org/draft/2020-12/schema"
description: the Snakemake config of awjpipe (workflow/config.yaml, --config)
type: object
additionalProperties: false
properties:
  fidelity:
    type: string
    enum: [test, draft, standard, fine, paper]
    description: a file in conf/fidelity/
  seeds:
    type: [string, integer]
    pattern: "^[0-9]+(,[0-9]+)*$"
    minimum: 0
    description: comma-separated non-negative seeds
  verification:
    type: string
    pattern: "^[a-z0-9_]+(,[a-z0-9_]+)*$"
    description: comma-separated verification scenes of awjpipe.scene_registry, or all
  out:
    type: string
    minLength: 1
  awj_overrides:
    type: string
    pattern: "^([A-Za-z_][A-Za-z0-9_.]*=[^ ]+( +|$))*$"
    description: space-separated Hydra overrides of every AWJ run (key=value)
  job_runtime_min:
    type: integer
    minimum: 0
    description: a cluster's time limit per job in minutes (0 for none)
  job_stop_margin_s:
    oneOf:
      - {type: number, exclusiveMinimum: 0}
      - {const: auto}
    description: how long before a job's time limit an SPH run checkpoints and stops, in s (auto for 5 min, or a quarter of a limit under 20 min)
  study:
    type: string
    pattern: "\\.yaml$"
  benchmarks:
    type: string
    enum: [full, quick]
    description: the sizes of `snakemake benchmarks` (quick skips PySPH)
required: [fidelity, seeds, verification, out, awj_overrides, job_runtime_min, job_stop_margin_s, study, benchmarks]
