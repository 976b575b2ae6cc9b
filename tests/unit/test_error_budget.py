"""twoscale/error_budget.py: V(alpha)'s budget from single impacts whose ratios are
known, the verdicts table from central draws written by hand, and the study's
error_budget key refused in one line when wrong."""

import json
import math

import pandas as pd
import pytest

from awjpipe.checks import ConfigError
from awjpipe.io.datasets import InputError
from awjpipe.plan import error_budget_plan, two_scale_study_plan
from awjpipe.twoscale.error_budget import budget_stage, verdicts_table_stage

SETTINGS = {"speed_m_s": 300.0, "seeds": [1, 2, 3], "criterion": "rubble", "default": "ts_a",
            "choices": {"patch": "ts_b"}}


def impact(root, name, ratio):
    path = root / name / "run.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps({"removal_ratio": {"rubble": ratio, "fractured": 99.0}}))
    return str(path)


def test_budget_mean_standard_error_and_paired_change(tmp_path):
    default = {1: 4.0, 2: 6.0, 3: 8.0}                 # mean 6, sample sd 2
    patch = {1: 5.0, 2: 6.5, 3: 9.5}                   # differences 1, 0.5, 1.5: mean 1, sd 0.5
    points, runs = [], []
    for choice, values in (("default", default), ("patch", patch)):
        for seed, ratio in values.items():
            points.append({"choice": choice, "angle_deg": 90.0, "seed": seed})
            runs.append(impact(tmp_path, f"{choice}{seed}", ratio))
    t = budget_stage(points, runs, SETTINGS, tmp_path / "budget.csv").iloc[0]
    assert t["removal_ratio_mean"] == pytest.approx(6.0)
    assert t["seeds_sem_pct"] == pytest.approx(100 * 2 / math.sqrt(3) / 6)
    assert t["patch_change_pct"] == pytest.approx(100 / 6)
    assert t["patch_change_sem_pct"] == pytest.approx(100 * 0.5 / math.sqrt(3) / 6)
    assert pd.read_csv(tmp_path / "budget.csv")["angle_deg"].tolist() == [90.0]


def test_budget_refuses_a_run_without_the_criterion(tmp_path):
    path = tmp_path / "run.json"
    path.write_text(json.dumps({"removal_ratio": {"fractured": 1.0}}))
    point = {"choice": "default", "angle_deg": 90.0, "seed": 1}
    with pytest.raises(InputError, match="removal_ratio.rubble"):
        budget_stage([point], [str(path)], SETTINGS, tmp_path / "budget.csv")


def central(root, name, eta, depth_90, holds):
    path = root / f"{name}.csv"
    row = {"draw": 0, "eta": eta, "B_90deg_c0.01_max_depth_m": depth_90,
           "B_90deg_c0.01_width_m": 1e-3, "A_90deg_c0.01_max_depth_m": 1.0,
           **{f"holds: {c}": h for c, h in holds.items()}}
    pd.DataFrame([row]).to_csv(path, index=False)
    return str(path)


def test_verdicts_table_counts_and_names_the_turned_claims(tmp_path):
    csvs = {"default": central(tmp_path, "d", 1e-6, 271e-6, {"deeper": False, "wider": True}),
            "solid": central(tmp_path, "s", 2e-6, 391e-6, {"deeper": True, "wider": True})}
    t = verdicts_table_stage(csvs, tmp_path / "verdicts.csv").set_index("choice")
    assert t.loc["solid", "B_90deg_depth_um"] == pytest.approx(391.0)
    assert "A_90deg_depth_um" not in t                 # case B's pits only
    assert t.loc["default", "claims_held"] == "1 of 2" and t.loc["solid", "claims_held"] == "2 of 2"
    assert t.loc["solid", "turned"] == "deeper" and t.loc["default", "turned"] == ""
    assert t.loc["default", "deeper"] == "does not hold" and t.loc["solid", "deeper"] == "holds"


def test_verdicts_table_refuses_a_missing_draw(tmp_path):
    with pytest.raises(InputError, match="missing"):
        verdicts_table_stage({"default": str(tmp_path / "none.csv")}, tmp_path / "v.csv")


VARIANTS = {"ts_a": {"overrides": [], "settings": {"angles": [30.0, 90.0], "criterion": "rubble"}},
            "ts_b": {"overrides": ["scene.patch_width=12"],
                     "settings": {"angles": [30.0, 90.0], "criterion": "rubble"}}}


def test_budget_plan_pairs_every_choice_with_the_default_seeds():
    budget = error_budget_plan({"speed": 300.0, "seeds": [1, 2], "default": "ts_a",
                                "choices": {"patch": "ts_b"}}, VARIANTS, "test")
    points = budget["points"]
    assert len(points) == 2 * 2 * 2 and len(budget["runs"]) == 8
    widths = {budget["runs"][p["run_id"]]["scene"]["patch_width"] for p in points
              if p["choice"] == "patch"}
    assert widths == {12.0}
    speeds = {budget["runs"][p["run_id"]]["scene"]["speed"] for p in points}
    assert speeds == {300.0}
    assert error_budget_plan(None, VARIANTS, "test")["points"] == []


@pytest.mark.parametrize("budget, message", [
    ({"speed": 300.0, "seeds": [1, 2], "default": "ts_x", "choices": {"patch": "ts_b"}},
     "study.two_scale.error_budget.default: allowed one of"),
    ({"speed": 300.0, "seeds": [1, 2], "default": "ts_a", "choices": {"patch": "ts_x"}},
     "study.two_scale.error_budget.choices.patch: allowed one of"),
    ({"speed": -1.0, "seeds": [1, 2], "default": "ts_a", "choices": {"patch": "ts_b"}},
     "study.two_scale.error_budget.speed: allowed"),
    ({"speed": 300.0, "seeds": [1], "default": "ts_a", "choices": {"patch": "ts_b"}},
     "study.two_scale.error_budget.seeds: allowed a list of at least 2"),
    ({"speed": 300.0, "seeds": [1, 1], "default": "ts_a", "choices": {"patch": "ts_b"}},
     "study.two_scale.error_budget.seeds: allowed distinct whole numbers"),
    ({"speed": 300.0, "seeds": [1, 2], "default": "ts_a", "choices": {}},
     "study.two_scale.error_budget.choices: allowed"),
    ({"speed": 300.0, "seeds": [1, 2], "default": "ts_a", "choices": {"patch": "ts_b"},
      "angles": [30.0]}, "study.two_scale.error_budget.angles: unknown key"),
])
def test_budget_plan_refuses_bad_keys_in_one_line(budget, message):
    with pytest.raises(ConfigError, match=message.replace(".", r"\.")) as err:
        error_budget_plan(budget, VARIANTS, "test")
    assert "\n" not in str(err.value)


def test_a_variant_overrides_only_its_library_scene_and_settings(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text("base: [fidelity=test]\ntwo_scale:\n  reference: ts_a\n  default: ts_a\n"
                     "  variants:\n    ts_a: {overrides: [sph.cfl=0.1]}\n")
    with pytest.raises(ConfigError, match=r"study\.two_scale\.variants\.ts_a\.overrides: "
                                          r"allowed a list of Hydra overrides of scene\.\* or "
                                          r"impact\.\* keys"):
        two_scale_study_plan(study, "test")
    study.write_text("base: [fidelity=test]\ntwo_scale:\n  reference: ts_a\n  default: ts_a\n"
                     "  variants: {ts_a: {}}\n  budget: {}\n")
    with pytest.raises(ConfigError, match=r"study\.two_scale\.budget: unknown key"):
        two_scale_study_plan(study, "test")


def test_a_variants_solid_formulation_and_reference_gradient_reach_its_library(tmp_path):
    study = tmp_path / "study.yaml"
    head = "base: [fidelity=test]\ntwo_scale:\n  reference: ts_a\n  default: ts_a\n  variants:\n"
    study.write_text(head + "    ts_a: {}\n    ts_l: {tl_gradient: linear}\n"
                     "    ts_u: {solid: updated}\n")
    plan = two_scale_study_plan(study, "test")
    assert plan["variants"]["ts_l"]["overrides"] == ["sph.tl_gradient=linear"]
    assert plan["variants"]["ts_u"]["overrides"] == ["sph.solid=updated"]
    runs = {v: {p["run_id"] for p in plan["variants"][v]["points"]}
            for v in ("ts_a", "ts_l", "ts_u")}
    assert not runs["ts_a"] & runs["ts_l"] and not runs["ts_a"] & runs["ts_u"]
    # the runs' physics: linear is the gradient's neutral value, left out of it
    assert {plan["runs"][r]["sph"]["tl_gradient"] for r in runs["ts_a"]} == {"quadratic"}
    assert not any("tl_gradient" in plan["runs"][r]["sph"] for r in runs["ts_l"])
    assert {plan["runs"][r]["sph"]["solid"] for r in runs["ts_u"]} == {"updated"}
    study.write_text(head + "    ts_a: {tl_gradient: cubic}\n")
    with pytest.raises(ConfigError, match=r"study\.two_scale\.variants\.ts_a\.tl_gradient: "
                                          r"allowed one of \['linear', 'quadratic'\], got 'cubic'"):
        two_scale_study_plan(study, "test")
