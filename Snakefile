# awjpipe: setup -> simulate -> profiles -> scale -> erosion_fit -> figures (+ report).
# The sweep (cases, angles, concentrations) comes from the Hydra configs in conf/
# (awjpipe.plan.plan); nothing is listed twice here.
#   snakemake all --cores 2                         # recommended fidelity (standard)
#   snakemake all --cores 2 --config fidelity=draft # fast look
#   snakemake all --report results/report.html      # the figure report
#   snakemake speed_vs_error --cores 2              # speed against error (conf/study)
#   snakemake strip --cores 2                       # the strip mode's process map
#   snakemake benchmarks --cores 2                  # the benchmarks (10-16 min)
#   snakemake all --workflow-profile workflow/profiles/slurm   # on a SLURM cluster

import os

from snakemake.utils import validate

# the configs are the working folder's conf/, which the rules' inputs name (`snakemake -d`
# runs on another copy); set, not read, before awjpipe is imported (its jobs inherit it)
os.environ.update(AWJPIPE_CONF_DIR=os.path.abspath("conf"))

from awjpipe.plan import impact_plan, plan
from awjpipe.config.compose import compose_config
from awjpipe.scene_registry import verification_set

configfile: "workflow/config.yaml"
validate(config, "workflow/schemas/config.schema.yaml")

FIDELITY = str(config["fidelity"])
SEEDS = [int(s) for s in str(config["seeds"]).split(",")]
SCENES = verification_set(config["verification"])   # `all`: every verification scene
AWJ_OVERRIDES = str(config["awj_overrides"]).split()
PLAN = plan(FIDELITY, SEEDS, AWJ_OVERRIDES)
IMPACT = impact_plan(FIDELITY)
_COMPOSED = compose_config([f"fidelity={FIDELITY}"])
ANALYSIS, PROCESS = _COMPOSED["analysis"], _COMPOSED["process"]
# the fidelity's keys the two-scale stages read (a change to another reruns none of them)
PROCESS_CELLS = {k: _COMPOSED["fidelity"][k] for k in ("process_dx", "process_dx_3d")}
ROOT = str(config["out"])
OUT = f"{ROOT}/{FIDELITY}"

report: "workflow/report/workflow.rst"

include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/two_scale.smk"
include: "workflow/rules/benchmarks.smk"

# On a cluster these run where snakemake runs, not as jobs: targets, config files, and
# the stages that read small tables and take seconds (a queued job costs more than they
# do). The SPH runs and the stages that read their particles or evolve a surface are jobs.
localrules: all, sph_3d, speed_vs_error, setup, impact_setup, flow_setup, study_setup, scale, erosion_fit,
    claims, throughput, pit_top_view, profiles_by_angle, profiles_by_concentration,
    profiles_in_time, depth_vs_vz, erosion_rate_vs_angle, verification_summary,
    impact_library_figure, impact_table, two_scale_scale, two_scale_erosion_fit,
    two_scale_summary, uncertainty, study_table, study_figure, study_convergence_figure,
    study_two_scale_table, study_two_scale_summary, study_two_scale_figure, benchmarks,
    benchmark_table, benchmark_figure, strip, strip_map

wildcard_constraints:
    run="[0-9a-f]{12}",
    flow="[0-9a-f]{12}",
    variant="[A-Za-z0-9_.-]+",
    case="[A-Za-z0-9]+",


rule all:
    default_target: True
    input:
        FIGURES,
        f"{OUT}/report/claims.csv",
        f"{OUT}/two_scale/summary.csv",
        f"{OUT}/two_scale/sensitivity.csv",
        f"{OUT}/report/throughput.csv",
