"""awjpipe.cost against the runs of the test-fidelity DAG: what a cluster is asked for
must cover what the runs used."""

import json

import pytest
import yaml

from awjpipe.cost import estimate, threads_for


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
        assert est["runtime_min"] * 60 >= 10 * run["wall_time_s"]
