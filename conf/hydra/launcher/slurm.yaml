# Hydra sweeps on a SLURM cluster: `awjpipe-run -m hydra/launcher=slurm <sweep>` submits
# one job per point through submitit (hydra-submitit-launcher; `pip install -e
# ".[cluster]"`). A scene's metrics.json lands in the sweep's folder as on one machine.
# Sizes: one scene on one thread fits these; a 3D run wants more (hydra.launcher.mem_gb=8
# cpus_per_task=2, its estimate: docs/cluster.md).
defaults:
  - submitit_slurm
  - _self_
timeout_min: 60
cpus_per_task: 1
mem_gb: 4
nodes: 1
tasks_per_node: 1
name: awjpipe-${hydra.job.name}
comment: awjpipe-run sweep
# numba takes the threads SLURM gave the job
setup:
  - export NUMBA_NUM_THREADS=$SLURM_CPUS_PER_TASK
# partition: compute        # SITE: the partition (the cluster's default if null)
# account: my_project       # SITE: the account to charge
