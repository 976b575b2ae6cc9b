"""awjpipe.cost against the runs of the test-fidelity DAG: what a cluster is asked for
must cover what the runs used; and its step follows the numerics' signal speeds."""

import json
import math

import pytest
import yaml

from awjpipe.config.compose import compose_config
from awjpipe.checks import ConfigError
from awjpipe.cost import JOB_START_S, estimate, jobs_under_limit, stop_margin_s, threads_for


@pytest.mark.slow
def test_the_estimate_covers_the_runs_it_plans_for(pipeline):
    out, _ = pipeline
    runs = sorted(out.glob("test/runs/*/run.json")) + sorted(out.glob("impacts/*/run.json"))
    assert len(runs) >= 10
    for path in runs:
        run = json.loads(path.read_text())
        cfg = yaml.safe_load((path.parent / "config.yaml").read_text())
        est = estimate(cfg, threads_for(cfg))
        # the AWJ step count is the CFL limit of the fastest sound speed at rest plus the
        # jet's speed, so it agrees closely; a single grain impact takes smaller steps
        # (the estimate was 0.80-0.82 of its steps), a sequence more again (0.54 for two
        # impacts: docs/cluster.md), which the time limit's minimum of 10 min covers
        if cfg["scene"]["name"] == "awj":
            assert 0.97 * run["steps"] <= est["steps"] <= 1.03 * run["steps"], (path, est)
        elif cfg["scene"]["impacts"] == 1:
            assert 0.75 * run["steps"] <= est["steps"] <= run["steps"], (path, est)
        assert est["particles"] >= run["particles"], (path, est)   # an upper bound
        # the estimate models the stepping, with a margin of 10; the first step also
        # compiles the kernels on a cold numba cache (up to a minute for the 3D run, where
        # the 2D runs have not compiled its dimension), which the 10-min minimum covers
        first = run["first_step_s"]
        assert 0 < first <= run["wall_time_s"], path
        assert est["runtime_min"] * 60 >= 10 * (run["wall_time_s"] - first) + first, path


def test_strain_free_grains_at_their_bulk_speed_take_fewer_steps():
    """With sph.strain_free_speed = bulk, the default, the estimate's step is set by
    one-particle grains at alumina's bulk speed (longitudinal: at their longitudinal
    speed); a resolved grain (4 spacings) keeps its longitudinal speed, and one of 2
    spacings, which does not span M, takes the bulk speed too."""
    longitudinal = ["sph.strain_free_speed=longitudinal"]
    awj = ["case=B", "fidelity=standard"]
    alumina = compose_config(awj)["scene"]["materials"]["abrasive"]
    c_b = alumina["eos"]["C"]
    c_l = math.hypot(c_b, math.sqrt(4.0 * alumina["shear_modulus"] / (3.0 * alumina["density"])))
    ratio = (estimate(compose_config(awj + longitudinal))["steps"]
             / estimate(compose_config(awj))["steps"])
    assert ratio == pytest.approx((c_l + 300.0) / (c_b + 300.0), rel=1e-3)
    for fidelity, changes in (("standard", False), ("test", True)):
        impact = ["scene=impact", f"fidelity={fidelity}"]
        steps = [estimate(compose_config(impact + extra))["steps"]
                 for extra in (longitudinal, [])]
        assert (steps[1] < 0.9 * steps[0]) == changes, (fidelity, steps)


def test_jobs_under_a_limit_cover_twice_the_estimate_in_their_stepping_time():
    est = {"wall_h": 45.6}   # a paper-fidelity 3D run on 2 threads
    assert stop_margin_s(1440) == 300.0 and stop_margin_s(1) == 15.0
    # each 24 h job steps for 24 h less its start-up and its 5 min margin
    stepping_h = 24 - (JOB_START_S + 300) / 3600
    assert jobs_under_limit(est, 1440) == math.ceil(2 * 45.6 / stepping_h) == 4
    assert jobs_under_limit(est, 2880) == 2
    assert jobs_under_limit({"wall_h": 1e-4}, 60) == 1
    with pytest.raises(ConfigError, match="job_runtime_min: allowed 0 or at least 1 min"):
        jobs_under_limit(est, 0.5)


def test_a_stop_margin_given_sets_the_jobs_stepping_time_and_must_leave_it_some():
    assert stop_margin_s(1, "auto") == 15.0 and stop_margin_s(1, 35) == 35.0
    # 60 s less 20 s of start-up and 35 s of margin: 5 s of stepping per job
    assert jobs_under_limit({"wall_h": 60 / 3600}, 1, 35) == math.ceil(2 * 60 / 5) == 24
    for bad in (0, 40, -1, "soon"):
        with pytest.raises(ConfigError, match=r"job_stop_margin_s: allowed auto or \(0, 40\) s"):
            stop_margin_s(1, bad)
