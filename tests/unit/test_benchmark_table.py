"""The report's benchmark table: each target judged from the benchmarks' JSON, and only
where the benchmark measured what the target names."""

import json
import math

import pandas as pd
import pytest

from awjpipe.analysis.benchmarks import benchmark_table_stage

MEASURED_ON = {"date_utc": "2026-12-17 05:00", "cpu": "a CPU", "llvm_cpu": "znver3",
               "logical_cpus": 2, "commit": "abc1234"}


def write(path, obj):
    path.write_text(json.dumps({**obj, "measured_on": MEASURED_ON}))
    return path


def throughput_row(dim, n, threads, rate):
    return {"dim": dim, "particles": n, "threads": threads, "particle_rhs_per_s": rate}


def scaling_row(dim, n, ms, bytes_per_particle):
    return {"dim": dim, "particles": n, "wall_per_step_s": ms * 1e-3,
            "bytes_per_particle": bytes_per_particle, "peak_rss_mib": 900.0,
            "baseline_rss_mib": 180.0}


@pytest.fixture
def inputs(tmp_path):
    throughput = write(tmp_path / "throughput.json", {"rows": [
        throughput_row(2, 10000, 1, 1.0e6), throughput_row(2, 10000, 2, 1.2e6),
        throughput_row(2, 19881, 1, 1.0e6), throughput_row(2, 19881, 2, 1.9e6),
        throughput_row(3, 19683, 1, 2.0e5), throughput_row(3, 19683, 2, 3.0e5),
        throughput_row(3, 97336, 1, 2.0e5), throughput_row(3, 97336, 2, 3.3e5)],
        # the rounds' ratio where it is given: 97 336 judged met on 1.75, not on 3.3/2.0
        "thread_ratios": [{"dim": 3, "particles": 97336, "threads": 2, "over": 1,
                           "paired_ratio_median": 1.75, "bare_loop_ratio_median": 1.93}]})
    scaling = write(tmp_path / "scaling.json", {"threads": 2, "rows": [
        scaling_row(2, 10000, 10.0, 3000.0), scaling_row(2, 1000000, 1000.0, 800.0),
        scaling_row(3, 10000, 40.0, 3000.0), scaling_row(3, 100000, 400.0, 1400.0)],
        "exponent_from_1e4": {"2d": 1.0, "3d": 1.0}})
    pysph = write(tmp_path / "vs_pysph.json", {"repeats": 3, "summary": [
        {"pair": "rings", "threads": 1, "pysph": 3.0e5, "awjpipe": 8.0e5, "ratio": 8 / 3},
        {"pair": "rings", "threads": 2, "pysph": 4.0e5, "awjpipe": 2.2e6, "ratio": 5.5,
         "paired_ratio_median": 4.5, "paired_ratios": [4.0, 4.5, 6.0],
         "awjpipe_sleep": 1.4e6, "sleep_ratio": 3.5, "sleep_paired_ratio_median": 3.3,
         "sleep_paired_ratios": [3.0, 3.3, 3.9]},
        {"pair": "impact", "threads": 2, "pysph": 2.0e5, "awjpipe": 1.1e6, "ratio": 5.5}]})
    return throughput, scaling, pysph, tmp_path / "benchmarks.csv"


def row(table, quantity, where):
    match = table[(table["quantity"] == quantity) & table["where"].str.startswith(where)]
    assert len(match) == 1, (quantity, where)
    return match.iloc[0]


def test_each_target_is_judged_where_it_was_measured(inputs):
    benchmark_table_stage(*inputs)
    table = pd.read_csv(inputs[-1])
    pysph = "awjpipe / PySPH per right-hand side"
    # judged on the median of the repeats' ratios, 4.5 < 5, not the medians' ratio 5.5
    rings = row(table, pysph, "rings, 2 threads")
    assert rings["verdict"] == "missed" and rings["value"] == pytest.approx(4.5)
    sleep = row(table, "awjpipe, workers sleeping, / PySPH per right-hand side", "rings, 2")
    assert sleep["verdict"].startswith("not judged") and sleep["value"] == pytest.approx(3.3)
    assert row(table, pysph, "rings, 1 thread")["verdict"].startswith("not judged")
    assert row(table, pysph, "impact, 2 threads")["verdict"].startswith("not judged")
    second = "2 threads over 1"
    assert row(table, second, "2D elastic block, 10000 ")["verdict"].startswith("not judged")
    met = row(table, second, "2D elastic block, 19881 ")
    assert met["verdict"] == "met" and met["value"] == pytest.approx(1.9)
    missed = row(table, second, "3D elastic block, 19683 ")
    assert missed["verdict"] == "missed" and missed["value"] == pytest.approx(1.5)
    paired = row(table, second, "3D elastic block, 97336 ")
    assert paired["verdict"] == "met" and paired["value"] == pytest.approx(1.75)
    assert "bare loop over the same list, in the same rounds: 1.93" in paired["detail"]
    exponent = "exponent k of time per step ~ N^k"
    assert row(table, exponent, "2D")["verdict"] == "met"
    # 3D reaches 1e5 only: the 1e4-1e6 target is not judged on it
    assert row(table, exponent, "3D")["verdict"].startswith("not judged")
    memory = "peak memory per particle"
    assert row(table, memory, "2D, 1000000")["verdict"] == "met"
    assert row(table, memory, "3D")["verdict"].startswith("not judged")
    assert (table["measured_on"].str.contains("commit abc1234")).all()


def test_a_missed_target_and_a_missing_pysph_run_are_said(inputs):
    throughput, scaling, _, out = inputs
    data = json.loads(scaling.read_text())
    data["rows"][1]["bytes_per_particle"] = 1100.0
    data["exponent_from_1e4"]["2d"] = 1.2
    scaling.write_text(json.dumps(data))
    table = benchmark_table_stage(throughput, scaling, None, out)
    assert row(table, "peak memory per particle", "2D")["verdict"] == "missed"
    assert row(table, "exponent k of time per step ~ N^k", "2D")["verdict"] == "missed"
    rings = row(table, "awjpipe / PySPH per right-hand side", "rings, 2 threads")
    assert math.isnan(rings["value"]) and "not run" in rings["verdict"]
