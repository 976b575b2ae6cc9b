"""The two-scale study's table: errors against the finest variant, the 10 % verdict of
the default and the Pareto front, on points whose answers are known."""

import json

import pytest

from awjpipe.config.compose import compose_config
from awjpipe.twoscale.study import table_stage, variant_config


def point(root, variant, library_s, depth, width, x, volume):
    path = root / variant / "point.json"
    path.parent.mkdir(parents=True)
    angles = [{"angle_deg": a, "max_depth": depth * a / 90, "width": width, "x_deepest": x,
               "removed_volume": volume} for a in (30.0, 90.0)]
    path.write_text(json.dumps({"library_wall_time_s": library_s, "evolution_wall_time_s": 1.0,
                                "angles": angles}))
    return path


def test_errors_verdict_and_front(tmp_path):
    paths = [point(tmp_path, "finest", 1000.0, 100e-6, 400e-6, -50e-6, 1e-12),
             point(tmp_path, "default", 100.0, 95e-6, 420e-6, -70e-6, 1.15e-12),
             point(tmp_path, "coarse", 10.0, 60e-6, 400e-6, -50e-6, 1e-12),
             point(tmp_path, "slow_and_poor", 500.0, 50e-6, 400e-6, -50e-6, 1e-12)]
    t = table_stage(paths, {"reference": "finest", "default": "default"},
                    tmp_path / "table.csv").set_index(["variant", "angle_deg"])
    d = t.loc[("default", 90.0)]
    assert d["max_depth_rel_error"] == pytest.approx(0.05)
    assert d["width_rel_error"] == pytest.approx(0.05)
    assert d["x_deepest_rel_error"] == pytest.approx(20e-6 / 400e-6)   # over the pit's width
    assert d["removed_volume_rel_error"] == pytest.approx(0.15)
    assert d["pareto_error"] == pytest.approx(0.15)
    assert d["within_10%"] == "does not hold"                        # the volume misses
    assert t.loc[("finest", 30.0), "within_10%"] == "reference"
    front = t.xs(90.0, level="angle_deg")["on_pareto_front"]
    assert front["default"] and front["coarse"] and not front["slow_and_poor"]
    assert (tmp_path / "table.csv").read_text().startswith("variant,")


def test_a_variant_with_scene_overrides_composes_with_the_fidelitys_process():
    """The patch variant's scene.* and impact.* overrides compose (on the impact scene),
    and the evolution keeps the fidelity's settings but the variant's CFL."""
    variant = {"overrides": ["scene.patch_width=12", "impact.sequence.patch_width=12",
                             "sph.solid=total_lagrangian"], "cfl": 0.25}
    cfg = variant_config("test", variant)
    plain = compose_config(["fidelity=test"])
    assert cfg["scene"]["patch_width"] == 12 and cfg["sph"]["solid"] == "total_lagrangian"
    assert cfg["process"]["cfl"] == 0.25
    assert {**cfg["process"], "cfl": plain["process"]["cfl"]} == plain["process"]
    assert cfg["analysis"] == plain["analysis"] and cfg["fidelity"] == plain["fidelity"]
