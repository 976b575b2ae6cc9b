"""plan.run_id: a run is named by its physics; a numerics key newer than the first
hashed runs, at its neutral value, stays out of that physics, so the run keeps its id."""

from awjpipe.plan import NEUTRAL_NUMERICS, physics, run_id


def test_a_neutral_numerics_key_stays_out_of_the_id_and_any_other_value_enters(compose):
    base = ["case=A", "fidelity=test"]
    neutral = compose(base + ["sph.av_switch=none"])
    switched = compose(base + ["sph.av_switch=balsara"])
    assert neutral["sph"]["av_switch"] == NEUTRAL_NUMERICS["av_switch"]
    assert "av_switch" not in physics(neutral)["sph"]
    assert physics(switched)["sph"]["av_switch"] == "balsara"
    assert run_id(switched) != run_id(neutral)
    assert run_id(compose(base)) == run_id(neutral)


def test_the_updated_materials_key_keeps_the_ids_of_runs_before_it(compose):
    base = ["scene=impact", "fidelity=test", "sph.solid=total_lagrangian"]
    assert "updated_materials" not in physics(compose(base))["sph"]
    grain_updated = compose(base + ["sph.updated_materials=[abrasive]"])
    assert physics(grain_updated)["sph"]["updated_materials"] == ["abrasive"]
    assert run_id(grain_updated) != run_id(compose(base))


def test_the_reference_gradient_names_a_run_only_where_the_solids_are_total_lagrangian(compose):
    base = ["scene=impact", "fidelity=test"]
    updated = [compose(base + ["sph.solid=updated", f"sph.tl_gradient={g}"])
               for g in ("linear", "quadratic")]
    assert run_id(updated[0]) == run_id(updated[1])
    assert "tl_gradient" not in physics(updated[1])["sph"]
    total = [compose(base + ["sph.solid=total_lagrangian", f"sph.tl_gradient={g}"])
             for g in ("linear", "quadratic")]
    assert run_id(total[0]) != run_id(total[1])
    assert physics(total[1])["sph"]["tl_gradient"] == "quadratic"
