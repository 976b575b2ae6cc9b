"""awjpipe on a real SLURM cluster: one node on this machine, started by
tests/cluster/start_slurm.sh (`.ci/run` starts it). The test-fidelity DAG runs through
workflow/profiles/slurm with one SPH job cancelled mid-run; the rerun recomputes only
what that job would have made; every SPH run is a SLURM job in `sacct`; the outputs are
byte for byte those of the local run; and a two-point Hydra sweep goes through
submitit. Skipped, with the reason, where no SLURM answers."""

import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

import pytest

from conftest import REPO, planned_jobs, snakemake
from awjpipe.plan import impact_plan, plan

STATUS = Path(os.environ.get("AWJPIPE_SLURM_STATUS", "/tmp/awjpipe-slurm.status"))
PROFILE = ["--workflow-profile", "workflow/profiles/slurm",
           # a one-node test cluster answers at once; a site keeps the plugin's 40 s
           "--slurm-init-seconds-before-status-checks", "2"]
# sacct reports a scancel'led job as "CANCELLED by <uid>", which the executor plugin
# (2.8.0) does not match, so it would wait on that job for ever; squeue says
# "CANCELLED". The run with the cancelled job follows its jobs with squeue; the rerun
# with sacct, the profile's default (docs/cluster.md).
BY_SQUEUE = ["--slurm-status-command", "squeue"]
# provenance, not results: wall times, and files that name the run's folder
NOT_COMPARED = {".timing.json", "run.json", "metrics.json", "calibration.json", "summary.csv",
                "throughput.csv",
                "hydra.yaml", "cli.log"}


def slurm_unavailable():
    """Why no SLURM cluster can be used here (None when one can)."""
    if shutil.which("sinfo") is None:
        why = "no sinfo on PATH"
    else:
        nodes = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True,
                               text=True)
        acct = subprocess.run(["sacct", "-n", "-X"], capture_output=True, text=True)
        if nodes.returncode or "idle" not in nodes.stdout.split() and "mixed" not in nodes.stdout:
            why = f"no idle node: sinfo said {(nodes.stdout + nodes.stderr).strip()!r}"
        elif acct.returncode:
            why = f"sacct failed: {acct.stderr.strip()!r}"
        else:
            return None
    started = STATUS.read_text().strip() if STATUS.exists() else "start_slurm.sh was not run"
    return f"SLURM unavailable ({why}); {started}. Start one: tests/cluster/start_slurm.sh (root)"


REASON = slurm_unavailable()
pytestmark = [pytest.mark.slow, pytest.mark.skipif(REASON is not None, reason=str(REASON))]


def sacct(since):
    """{job id: (state, comment)} of the jobs submitted since `since`."""
    out = subprocess.run(["sacct", "-X", "-n", "-P", "--starttime", since,
                          "--format=JobID,State,Comment"],
                         capture_output=True, text=True, check=True).stdout
    rows = (line.split("|", 2) for line in out.splitlines() if line)
    return {job: (state.split()[0], comment) for job, state, comment in rows}


def sacct_once_listed(since, job_ids, wait_s=60.0):
    """sacct(since) once it lists every job of `job_ids` as ended: the accounting can
    lag a job's end by seconds (an array task has been missing from sacct after
    submitit had its result)."""
    deadline = time.time() + wait_s
    while True:
        jobs = sacct(since)
        ended = all(j in jobs and jobs[j][0] not in ("PENDING", "RUNNING") for j in job_ids)
        if ended or time.time() > deadline:
            return jobs
        time.sleep(1.0)


def files(root):
    """{relative path: (mtime_ns, sha256)} under `root`, logs left out."""
    root = Path(root)
    return {str(p.relative_to(root)): (p.stat().st_mtime_ns,
                                       hashlib.sha256(p.read_bytes()).hexdigest())
            for p in root.rglob("*") if p.is_file() and "logs" not in p.parts}


def runs_in_all():
    """The SPH runs of the test DAG's target `all` (pit3d belongs to sph_3d)."""
    return {run for case, points in plan("test")["cases"].items() if case != "pit3d"
            for run, _ in points}


def compared(name):
    return not any(name.endswith(suffix) for suffix in NOT_COMPARED)


def cancel_first_simulation(proc):
    """Wait for the first SPH run to be running as a SLURM job; cancel it; its run id."""
    deadline = time.time() + 600
    while time.time() < deadline and proc.poll() is None:
        queue = subprocess.run(["squeue", "-h", "-o", "%i|%k|%T"], capture_output=True,
                               text=True).stdout
        for line in queue.splitlines():
            job, comment, state = line.split("|")
            if comment.startswith("rule_simulate_wildcards_") and state == "RUNNING":
                subprocess.run(["scancel", job], check=True)
                return job, comment.rsplit("_", 1)[1]
        time.sleep(0.2)
    raise AssertionError("no simulate job ran on SLURM")


@pytest.fixture(scope="module")
def slurm_run(tmp_path_factory, pipeline):
    """The test DAG on SLURM: first run with one simulation cancelled, then the rerun."""
    local, cfg = pipeline
    out = tmp_path_factory.mktemp("slurm") / "results"
    cfg = cfg[cfg.index("--config"):]   # in the repository, as a user runs it
    cfg = [c if not c.startswith("out=") else f"out={out}" for c in cfg]
    since = datetime.now().strftime("%Y-%m-%dT%H:%M:%S")
    # its log to a file: a pipe left unread while the test waits for a job to cancel
    # fills, and Snakemake then stops at its next line
    first_log = out.parent / "first_run.log"
    with open(first_log, "w") as log_file:
        first = subprocess.Popen([sys.executable, "-m", "snakemake", "all", *PROFILE,
                                  *BY_SQUEUE, *cfg], cwd=REPO, stdout=log_file,
                                 stderr=subprocess.STDOUT)
        cancelled, run = cancel_first_simulation(first)
        first.wait(timeout=1200)
    log = first_log.read_text()
    before = files(out)
    plan_after = planned_jobs(snakemake("all", "-n", *PROFILE, *cfg))
    snakemake("all", *PROFILE, *cfg, timeout=1200)
    return {"out": out, "local": local, "since": since, "cancelled": cancelled, "run": run,
            "first_rc": first.returncode, "first_log": log, "before": before,
            "plan_after": plan_after, "after": files(out)}


def test_a_cancelled_job_fails_the_first_run_and_only_its_chain_reruns(slurm_run):
    s = slurm_run
    assert s["first_rc"] != 0, s["first_log"][-2000:]
    assert f"SLURM-job '{s['cancelled']}' failed" in s["first_log"]
    test_dir = s["out"] / "test" / "runs" / s["run"]
    assert f"test/runs/{s['run']}/run.json" not in s["before"], "a cancelled run left output"
    # the rerun plans the cancelled simulation and nothing that ran beside it
    assert s["plan_after"]["simulate"] == 1
    assert not {"impact_run", "verify", "impact_table"} & set(s["plan_after"])
    assert (test_dir / "run.json").exists()
    # every file the first run made is untouched by the rerun
    changed = [k for k, v in s["before"].items() if s["after"].get(k) != v]
    assert not changed, changed


def test_every_sph_run_was_a_slurm_job(slurm_run):
    jobs = sacct(slurm_run["since"])
    done = {comment for state, comment in jobs.values() if state == "COMPLETED"}
    impacts = impact_plan("test")["runs"]
    assert {f"rule_simulate_wildcards_{r}" for r in runs_in_all()} <= done
    assert {f"rule_impact_run_wildcards_{r}" for r in impacts} <= done
    assert jobs[slurm_run["cancelled"]][0] == "CANCELLED"


def test_slurm_outputs_equal_the_local_run_byte_for_byte(slurm_run):
    local = {k: v[1] for k, v in files(slurm_run["local"]).items()}
    remote = {k: v[1] for k, v in slurm_run["after"].items()}
    made = {k for k in remote if compared(k)}
    assert made <= set(local)   # the local run also made sph_3d
    differ = sorted(k for k in made if remote[k] != local[k])
    assert not differ, differ
    points = sum(len({run for run, _ in pts}) for case, pts in plan("test")["cases"].items()
                 if case != "pit3d")   # a run shared by cases has a profile in each
    # SPH and two-scale (the sensitivity table's footprints and the coupled row make
    # their own beside them)
    own = [k for k in made if k.endswith("profiles.nc") and not
           k.startswith(("test/two_scale/sensitivity/", "test/two_scale/coupled/"))]
    assert len(own) == 2 * points
    assert any(k.startswith("test/two_scale/sensitivity/") for k in made)
    assert any(k.startswith("test/two_scale/coupled/") and k.endswith("stage_1/flow.nc")
               for k in made)
    assert sum(k.startswith("test/figures/") and k.endswith(".png") for k in made) == 8


def test_a_hydra_sweep_runs_as_slurm_jobs_through_submitit(tmp_path):
    since = datetime.now().strftime("%Y-%m-%dT%H:%M:%S")
    sweep = tmp_path / "sweep"
    proc = subprocess.run(["awjpipe-run", "-m", "hydra/launcher=slurm", "scene=jh2_point",
                           "scene.strain_rate=1.0e3,1.0e4", f"hydra.sweep.dir={sweep}"],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    local = tmp_path / "local"
    subprocess.run(["awjpipe-run", "scene=jh2_point", "scene.strain_rate=1.0e4",
                    f"hydra.run.dir={local}"], cwd=REPO, capture_output=True, check=True)
    metrics = {p.parent.name: json.loads(p.read_text())
               for p in sweep.glob("jh2_point/*/metrics.json")}
    assert set(metrics) == {"scene.strain_rate=1000.0", "scene.strain_rate=10000.0"}
    assert all(m["passed"] for m in metrics.values())
    assert (metrics["scene.strain_rate=10000.0"]["metrics"]
            == json.loads((local / "metrics.json").read_text())["metrics"])
    job_ids = {p.name for p in (sweep / ".submitit").iterdir() if p.is_dir() and "_" in p.name}
    jobs = sacct_once_listed(since, job_ids)
    assert len(job_ids) == 2 and all(jobs[j][0] == "COMPLETED" for j in job_ids), (job_ids, jobs)


# a test-fidelity run under jobs of 1 min that stop 35 s before their end, so that each
# steps for about 20 s: 7e-6 s took 3 jobs on a 2-core EPYC host (docs/cluster.md)
LONG_AWJ = "fidelity.duration=7.0e-6"
LONG_RUN = [f"awj_overrides={LONG_AWJ}", "job_stop_margin_s=35"]


def test_a_run_longer_than_its_job_finishes_in_continuations(tmp_path):
    # the kernels compiled first: from a cold numba cache a 1 min job would spend its
    # minute compiling, before any step could checkpoint
    from awjpipe.cli import run_scene
    from awjpipe.config.compose import compose_config
    run_scene(compose_config(["case=B", "fidelity=test", "fidelity.duration=1e-8"]),
              tmp_path / "warm")
    run = next(r for r, point in plan("test", [1], [LONG_AWJ])["cases"]["B"]
               if point["angle_deg"] == 90.0)
    since = datetime.now().strftime("%Y-%m-%dT%H:%M:%S")
    outs = {where: tmp_path / where for where in ("slurm", "local")}
    target = {where: f"{out}/test/runs/{run}/run.json" for where, out in outs.items()}
    cfg = ["--config", "fidelity=test", *LONG_RUN]
    local = subprocess.Popen([sys.executable, "-m", "snakemake", target["local"], "--cores", "1",
                              *cfg, f"out={outs['local']}"], cwd=REPO, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
    snakemake(target["slurm"], *PROFILE, *cfg, f"out={outs['slurm']}", "job_runtime_min=1",
              timeout=1200)
    log, _ = local.communicate(timeout=600)
    assert local.returncode == 0, log[-3000:]
    chain = sorted((job for job, (state, comment) in sacct(since).items()
                    if comment == f"rule_simulate_wildcards_{run}"), key=int)
    states = [sacct(since)[job][0] for job in chain]
    # each job but the last stopped at its limit with its checkpoint written
    assert len(chain) >= 2 and states == ["FAILED"] * (len(chain) - 1) + ["COMPLETED"], states
    runs = {where: out / "test" / "runs" / run for where, out in outs.items()}
    for name in ("particles.h5", "particles.xdmf"):
        assert (runs["slurm"] / name).read_bytes() == (runs["local"] / name).read_bytes(), name
    walls = {"wall_time_s", "first_step_s", "particle_steps_per_s"}
    records = {where: {k: v for k, v in json.loads((d / "run.json").read_text()).items()
                       if k not in walls} for where, d in runs.items()}
    assert records["slurm"] == records["local"]
    assert sorted(p.name for p in runs["slurm"].iterdir()) == sorted(
        p.name for p in runs["local"].iterdir())   # no checkpoint and no debris left
