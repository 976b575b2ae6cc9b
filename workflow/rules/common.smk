# Paths and code dependencies shared by the rules.
import functools
import glob
import json
import math
from pathlib import Path

from awjpipe.cost import describe, estimate, jobs_under_limit, stop_margin_s, threads_for
from awjpipe.io.atomic import timing_path
from awjpipe.io.datasets import CONFIG_SCHEMA
from awjpipe.plan import (awj_numerics_overrides, flow_plan, footprint_variants, plan,
                          study_fidelity, study_plan, two_scale_study_plan, uncertainty_parts)
from awjpipe.scene_registry import module, names
from awjpipe.source_files import code_of

# A run depends on the files its scene's module runs, read from the imports along every
# chain (awjpipe.source_files.code_of), so a change to one verification scene reruns that
# scene alone and a module a scene comes to import is a dependency at once.
def scene_code(scene):
    return code_of(module(scene))


AWJ_CODE = scene_code("awj")
TWO = f"{OUT}/two_scale"
# impact runs are named by a hash of their physics, so every fidelity and the study
# share one pool of them
IMPACTS = f"{ROOT}/impacts"
# the water-only flow runs of the tracked footprint, a pool named by their physics too
FLOWS = flow_plan(FIDELITY, PLAN["runs"])
FINE_FLOWS = flow_plan(FIDELITY, PLAN["runs"], refine=2)   # the flow's resolution check
VARIANTS = footprint_variants(FIDELITY)   # the footprint sensitivity table's rows
FLOW_RUNS = f"{ROOT}/flows"
FLOW_CODE = scene_code("flow")
ABRASIVE_DENSITY = next(iter(PLAN["runs"].values()))["scene"]["materials"]["abrasive"]["density"]
IMPACT_CODE = scene_code("impact")
TWO_SCALE_CODE = sorted(glob.glob("src/awjpipe/twoscale/*.py"))
ANALYSIS_CODE = [f"src/awjpipe/analysis/{m}.py" for m in ("profiles", "stages", "zeng_kim", "fits")]
PLOT_CODE = ["src/awjpipe/plots/figures.py", "src/awjpipe/plots/verification.py"]
FIGURE_NAMES = ["pit_top_view", "profiles_by_angle", "depth_vs_vz", "profiles_by_concentration",
                "profiles_in_time", "erosion_rate_vs_angle", "verification_summary",
                "impact_library"]
FIGURES = [f"{OUT}/figures/{name}.png" for name in FIGURE_NAMES]


# a cluster's time limit per job (job_runtime_min; 0: none). An AWJ run that needs more
# checkpoints STOP_MARGIN_S before it, exits with status 75, and Snakemake's retries
# continue it in the next job (docs/cluster.md, "Runs longer than a job")
JOB_RUNTIME_MIN = int(config["job_runtime_min"])
STOP_MARGIN = config["job_stop_margin_s"]
STOP_MARGIN_S = stop_margin_s(JOB_RUNTIME_MIN, STOP_MARGIN) if JOB_RUNTIME_MIN else None


def run_resources(config_of):
    """Memory, time limit and a printed estimate of an SPH run rule's jobs, from the run's
    resolved config (`config_of(run)`) and awjpipe.cost: a cluster is asked for these
    (workflow/profiles/slurm) and `snakemake -n` prints them per job."""
    @functools.cache
    def cost(run, threads):   # once per job, not once per resource
        return estimate(config_of(run), threads)
    return {"mem_mb": lambda w, threads: cost(w.run, threads)["mem_mb"],
            # capped at a cluster's limit per job, past which the run continues
            "runtime": lambda w, threads: min(cost(w.run, threads)["runtime_min"],
                                              JOB_RUNTIME_MIN or math.inf),
            "estimate": lambda w, threads: describe(cost(w.run, threads), threads)}


def continuations(runs):
    """The retries of `simulate`: the most jobs any of `runs` ({id: config}) takes
    under JOB_RUNTIME_MIN, and one to spare; none without a limit."""
    if not JOB_RUNTIME_MIN:
        return 0
    return max(jobs_under_limit(estimate(cfg, threads_for(cfg)), JOB_RUNTIME_MIN, STOP_MARGIN)
               for cfg in runs.values())


def impact_config(run):
    """An impact run's config: the pipeline's library or, only when asked, the study's."""
    return IMPACT["runs"][run] if run in IMPACT["runs"] else TWO_SCALE_STUDY()["runs"][run]


def two_scale_profiles(case):
    return [f"{TWO}/cases/{case}/runs/{run}/profiles.nc" for run in case_runs(case)]


def flows_and_tracks(flows):
    """flow.nc, tracks.nc, ... of a flow plan's runs in the order of their angles."""
    runs = sorted(flows["runs"], key=lambda f: flows["runs"][f]["scene"]["angle"])
    return [path for f in runs for path in (f"{FLOW_RUNS}/{f}/flow.nc", f"{TWO}/tracks/{f}.nc")]


def run_tracks(wildcards):
    """The tracks of an AWJ run's jet, where the footprint is the tracked one."""
    if PROCESS["footprint"]["source"] != "tracked":
        return []
    return [f"{TWO}/tracks/{FLOWS['of_run'][wildcards.run]}.nc"]


def flow_dir(run):
    """The flat coating's flow run of an AWJ run's jet."""
    return f"{FLOW_RUNS}/{FLOWS['of_run'][run]}"


COUPLING_STAGES = int((PROCESS.get("coupling") or {}).get("stages", 1))
# the sensitivity table's coupled row, where the footprint is tracked and coupled
COUPLED = PROCESS["footprint"]["source"] == "tracked" and COUPLING_STAGES > 1


# the bootstrap draws carried to the verdicts (twoscale/uncertainty.py), the fidelity's
# number where it names one
_DRAWS = _COMPOSED["fidelity"].get("uncertainty_draws")
UNCERTAINTY_DRAWS = int(_DRAWS if _DRAWS is not None
                        else (PROCESS.get("uncertainty") or {}).get("draws", 0))
UNCERTAINTY_PARTS = uncertainty_parts(UNCERTAINTY_DRAWS)


def coupled_profiles(stages, case):
    return [f"{TWO}/coupled/k{stages}/cases/{case}/runs/{run}/profiles.nc"
            for run in case_runs(case)]


def case_runs(case):
    return sorted({run for run, _ in PLAN["cases"][case]})


def case_run(case, angle):
    """The run of a case's point at an angle (the first seed)."""
    return next(run for run, point in PLAN["cases"][case] if point["angle_deg"] == angle)


def case_profiles(case):
    return [f"{OUT}/cases/{case}/runs/{run}/profiles.nc" for run in case_runs(case)]


# The speed-vs-error study: its plan (every variant at every angle) is composed only
# when a study target is in the DAG, since that takes a few seconds.
STUDY_FILE = str(config["study"])
STUDY_OUT = f"{ROOT}/study/{Path(STUDY_FILE).stem}"


@functools.cache
def STUDY():
    return study_plan(STUDY_FILE)


@functools.cache
def STUDY_FIDELITY():
    """The study's fidelity: read once, since input functions ask for it per job."""
    return study_fidelity(STUDY_FILE)


@functools.cache
def TWO_SCALE_STUDY():
    return two_scale_study_plan(STUDY_FILE, STUDY_FIDELITY())


@functools.cache
def study_case_runs():
    """Every case's runs at the study's fidelity (the pipeline's, its default seeds)."""
    cases = plan(STUDY_FIDELITY())["cases"]
    return {case: sorted({run for run, _ in cases[case]}) for case in "ABC"}


def study_case_footprints(cases="ABC"):
    """The pipeline's footprints of `cases` at the study's fidelity."""
    runs = sorted({run for case in cases for run in study_case_runs()[case]})
    return [f"{ROOT}/{STUDY_FIDELITY()}/two_scale/footprints/{run}.nc" for run in runs]


def two_scale_study_footprints(wildcards):
    """Case B's footprints: those the study's two-scale points evolve."""
    return study_case_footprints("B")


def error_budget_choices():
    """{choice: two-scale variant} of the study's error budget, the default first."""
    settings = TWO_SCALE_STUDY()["error_budget"]["settings"]
    return {"default": settings["default"], **settings["choices"]} if settings else {}


def error_budget_targets():
    if not error_budget_choices():
        return []
    return [f"{STUDY_OUT}/error_budget.csv", f"{STUDY_OUT}/error_budget_verdicts.csv"]


def study_points(wildcards=None):
    return [f"{STUDY_OUT}/points/{p['run_id']}.json" for p in STUDY()["points"]]


def study_check_code(wildcards):
    """The code of the scene that a study check runs (every scene's where it names none)."""
    overrides = STUDY()["verification"][wildcards.check]["overrides"]
    scenes = [o.split("=", 1)[1] for o in overrides if o.startswith("scene=")]
    if scenes:
        return scene_code(scenes[-1])
    return code_of(*map(module, names()))


def study_checks(wildcards=None):
    return [f"{STUDY_OUT}/verification/{check}/metrics.json" for check in STUDY()["verification"]]
