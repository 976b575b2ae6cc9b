# awjpipe: setup -> simulate -> profiles -> scale -> erosion_fit -> figures (+ report).
# The sweep (cases, angles, concentrations) comes from the Hydra configs in conf/
# (awjpipe.workflow.plan); nothing is listed twice here.
#   snakemake all --cores 2                         # recommended fidelity (standard)
#   snakemake all --cores 2 --config fidelity=draft # fast look
#   snakemake all --report results/report.html      # the figure report
#   snakemake speed_vs_error --cores 2              # speed against error (conf/study)

from awjpipe.workflow import plan
from awjpipe.config.compose import compose_config

FIDELITY = str(config.get("fidelity", "standard"))
SEEDS = [int(s) for s in str(config.get("seeds", "1")).split(",")]
SCENES = str(config.get(
    "verification", "water_hammer,elastic_bar,oscillating_plate,rings,jh2_point,slip,spall")).split(",")
PLAN = plan(FIDELITY, SEEDS)
ANALYSIS = compose_config([f"fidelity={FIDELITY}"])["analysis"]
ROOT = str(config.get("out", "results"))
OUT = f"{ROOT}/{FIDELITY}"

report: "workflow/report/workflow.rst"

include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/study.smk"


rule all:
    default_target: True
    input:
        FIGURES,
        f"{OUT}/report/claims.csv",
