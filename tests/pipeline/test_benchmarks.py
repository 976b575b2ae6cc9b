"""`snakemake benchmarks` at its quick size: the benchmarks run, and the report's table
and figure are made from what they measured."""

import json

import numpy as np
import pandas as pd
import pytest

from awjpipe.analysis.benchmarks import thread_pairs
from conftest import planned_jobs, snakemake


@pytest.mark.slow
def test_quick_benchmarks_reach_the_report(tmp_path):
    cfg = ["--config", "benchmarks=quick", f"out={tmp_path}"]
    snakemake("benchmarks", "--cores", "2", *cfg)
    bench = tmp_path / "benchmarks" / "quick"
    throughput = json.loads((bench / "throughput.json").read_text())
    scaling = json.loads((bench / "scaling.json").read_text())
    table = pd.read_csv(bench / "benchmarks.csv")

    rate = {r["threads"]: r["particle_rhs_per_s"] for r in throughput["rows"]}
    second = table[table["quantity"] == "2 threads over 1"].iloc[0]
    assert second["value"] == pytest.approx(rate[2] / rate[1], rel=1e-3)
    assert second["verdict"] in ("met", "missed")   # 19 881 particles: judged
    exponent = table[table["quantity"].str.startswith("exponent")].iloc[0]
    assert exponent["value"] == pytest.approx(scaling["exponent_from_1e4"]["2d"], rel=1e-3)
    assert exponent["verdict"].startswith("not judged")   # quick stops at 2e4
    assert "not run" in table[table["benchmark"] == "vs_pysph"].iloc[0]["verdict"]
    assert (bench / "benchmarks.png").stat().st_size > 10_000
    # the figure draws what the benchmarks measured (plots/figures.shown, beside the PNG)
    cost, threads, pysph = json.loads((bench / "benchmarks.shown.json").read_text())["axes"]
    rows = sorted((r for r in scaling["rows"] if r["dim"] == 2), key=lambda r: r["particles"])
    line = next(ln for ln in cost["lines"] if ln["label"].startswith("2D, fitted k = "))
    assert line["points"] == len(rows)
    assert line["x"] == pytest.approx([rows[0]["particles"], rows[-1]["particles"]])
    per_step = 1e3 * np.array([r["wall_per_step_s"] for r in rows])
    assert line["y"] == pytest.approx([per_step.min(), per_step.max()])
    assert line["label"] == f"2D, fitted k = {scaling['exponent_from_1e4']['2d']:.2f}"
    assert cost["xscale"] == cost["yscale"] == "log" and "per step [ms]" in cost["ylabel"]
    ratios = [ratio for *_, ratio in thread_pairs(throughput)]
    assert threads["bars"]["count"] == len(ratios)
    assert threads["bars"]["heights"] == pytest.approx([min(ratios), max(ratios)])
    assert any("PySPH not run" in text for text in pysph["texts"])

    assert planned_jobs(snakemake("benchmarks", "-n", *cfg)) == {}
    report = tmp_path / "report.html"
    snakemake("benchmarks", "--cores", "1", *cfg, "--report", str(report))
    text = report.read_text(errors="ignore")
    assert "benchmarks.csv" in text and "benchmarks.png" in text
