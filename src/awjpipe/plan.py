"""The sweep that `snakemake all` runs, derived from the Hydra configs (never listed
in the Snakefile): every point of every case's `hydra.sweeper.params`, for every
seed. A run is identified by a hash of its resolved physics (scene, materials,
numerics, fidelity; not the case name), so physically identical points of
different cases (case A at 1 %, case B at 30 deg and case C) are one run.
"""

import hashlib
import itertools
import json
import math

from omegaconf import OmegaConf

from awjpipe.checks import ConfigError, known_keys, number, numbers
from awjpipe.config.compose import compose_config, sweep_params
from awjpipe.sph.choices import SOLID_FORMULATIONS, TL_GRADIENTS

CASES = ("A", "B", "C", "pit3d")
DESCRIPTIVE = ("name", "reductions", "dx_3d", "duration_3d")
# fidelity keys of the two-scale model: no AWJ run reads them
TWO_SCALE_FIDELITY = ("grain_spacings", "impact_grid", "process_dx", "process_dx_3d", "flow_dx",
                      "flow_duration", "footprint_variants", "uncertainty_draws")
# the fidelity keys the impact and the flow scene read
IMPACT_FIDELITY = ("dim", "grain_spacings", "wall_layers")
FLOW_FIDELITY = ("dim", "flow_dx", "flow_duration", "wall_layers")
# the jet of an AWJ run that its flow run copies
FLOW_FROM_AWJ = ("angle", "speed", "nozzle_diameter", "standoff", "prefill_gap")
SEQUENCE_PATCH = ("patch_width", "patch_depth", "impact_spread")   # scene keys a sequence sets
IMPACT_KEYS = {"angles", "speeds", "seeds", "reference_speed", "sizes", "size_angles",
               "size_seeds", "sequence", "criterion", "law", "bootstrap"}
# numerics keys newer than the first hashed runs, at the value that computes what a run
# computed before the key existed: left out of a run's physics, so its id stays
NEUTRAL_NUMERICS = {"av_switch": "none", "updated_materials": [], "tl_gradient": "linear"}
# read by total-Lagrangian solids only: left out of a run whose solids are updated
TOTAL_LAGRANGIAN_NUMERICS = ("tl_gradient",)
STUDY_KEYS = {"name", "angles", "base", "reference", "default", "verification", "variants",
              "two_scale"}


def physics(cfg):
    """The part of a resolved config that decides what a run computes (the fidelity's
    name and reductions describe it; dx_3d and duration_3d only reach a run through
    the pit3d case, which copies them into dx and duration)."""
    if cfg["scene"]["name"] == "impact":
        fidelity = {k: cfg["fidelity"][k] for k in IMPACT_FIDELITY}
    elif cfg["scene"]["name"] == "flow":
        fidelity = {k: cfg["fidelity"][k] for k in FLOW_FIDELITY}
    else:
        fidelity = {k: v for k, v in cfg["fidelity"].items()
                    if k not in DESCRIPTIVE + TWO_SCALE_FIDELITY}
    updated = cfg["sph"]["solid"] == "updated"
    sph = {k: v for k, v in cfg["sph"].items()
           if (k not in NEUTRAL_NUMERICS or v != NEUTRAL_NUMERICS[k])
           and not (updated and k in TOTAL_LAGRANGIAN_NUMERICS)}
    return {"sph": sph, "scene": cfg["scene"], "fidelity": fidelity}


def run_id(cfg):
    blob = json.dumps(physics(cfg), sort_keys=True, default=str)
    return hashlib.sha1(blob.encode()).hexdigest()[:12]


def run_config(cfg):
    """What a run's config.yaml holds, and so what reruns it: its physics and the case
    it was first planned for (the profiles stage's default experiment times), not the
    analysis settings or the fidelity's descriptions."""
    return {**physics(cfg), "case": cfg["case"]}


def plan(fidelity, seeds=(1,), overrides=()):
    """{"runs": {run_id: run_config}, "cases": {case: [(run_id, point)]}}; `overrides`
    (Hydra's, e.g. "fidelity.duration=4e-6") apply to every AWJ run."""
    runs, cases = {}, {}
    for case in CASES:
        base = [f"case={case}", f"fidelity={fidelity}", *overrides]
        sweep = sweep_params(base)
        keys = list(sweep)
        values = [sweep[k].split(",") for k in keys]
        cases[case] = []
        for combo in itertools.product(*values):
            for seed in seeds:
                point = [f"{k}={v}" for k, v in zip(keys, combo)] + [f"scene.seed={seed}"]
                cfg = compose_config(base + point)
                rid = run_id(cfg)
                runs.setdefault(rid, run_config(cfg))
                point = {"angle_deg": cfg["scene"]["angle"],
                         "concentration": cfg["scene"]["concentration"], "seed": seed}
                cases[case].append((rid, point))
    return {"runs": runs, "cases": cases}


def flow_plan(fidelity, awj_runs, refine=1):
    """The water-only flow runs (scene flow) that the tracked footprint needs: one per
    distinct jet of the AWJ runs (`plan(...)["runs"]`), over the flat coating, at the
    fidelity's flow spacing / `refine`: {"runs": {flow_id: config}, "of_run": {awj
    run_id: flow_id}}."""
    base = compose_config(("scene=flow", f"fidelity={fidelity}"))
    base["fidelity"]["flow_dx"] = base["fidelity"]["flow_dx"] / refine
    runs, of_run = {}, {}
    for rid, awj in awj_runs.items():
        scene = {**base["scene"], **{k: awj["scene"][k] for k in FLOW_FROM_AWJ}}
        cfg = {**base, "scene": scene}
        fid = run_id(cfg)
        runs.setdefault(fid, {**physics(cfg), "case": {"name": "flow"}})
        of_run[rid] = fid
    return {"runs": runs, "of_run": of_run}


# bootstrap draws per job of the uncertainty stage: the default 31 go 8, 8, 8, 7, so the
# last job is not a lone draw or a long part that one core runs while the other idles
DRAWS_PER_PART = 8


def uncertainty_parts(draws):
    """How many jobs the uncertainty stage's central draw and `draws` resampled ones
    take (none without resampled draws)."""
    return math.ceil((int(draws) + 1) / DRAWS_PER_PART) if int(draws) > 0 else 0


def footprint_variants(fidelity):
    """The footprint variants of process.sensitivity that a fidelity runs
    (`fidelity.footprint_variants`; all where it is null), in their order."""
    cfg = compose_config((f"fidelity={fidelity}",))
    variants = dict(cfg["process"].get("sensitivity") or {})
    chosen = cfg["fidelity"].get("footprint_variants")
    if chosen is None:
        return variants
    unknown = sorted(set(chosen) - set(variants))
    if unknown:
        raise ConfigError(f"fidelity.footprint_variants: allowed names of process.sensitivity "
                          f"{sorted(variants)}, got {unknown[0]!r}")
    return {name: variants[name] for name in variants if name in chosen}


def impact_settings(fidelity, fidelity_overrides=()):
    """The impact library's settings (conf/impact) with the fidelity's `impact_grid`
    over them (the test fidelity trims the grid)."""
    cfg = compose_config(("scene=impact", f"fidelity={fidelity}", *fidelity_overrides))
    settings = {**cfg["impact"], **(cfg["fidelity"].get("impact_grid") or {})}
    known_keys(settings, IMPACT_KEYS, "impact")
    return settings


def impact_plan(fidelity, fidelity_overrides=()):
    """The impact library of a fidelity: {"settings": ..., "runs": {run_id: config},
    "points": [{role, angle_deg, speed_m_s, seed, grain_diameter_m, impacts, run_id}]}:
    role `library` (every angle x speed x seed at the default grain size), `size` (the
    other sizes at `size_angles`, the reference speed, `size_seeds`) and `sequence`
    (`sequence.impacts` impacts on one patch at `sequence.angles`)."""
    st = impact_settings(fidelity, fidelity_overrides)
    base = compose_config(("scene=impact", f"fidelity={fidelity}", *fidelity_overrides))
    default_d = base["scene"]["grain_diameter"]
    seq = st.get("sequence") or {}
    points = [("library", a, v, s, default_d, 1)
              for a in st["angles"] for v in st["speeds"] for s in st["seeds"]]
    points += [("size", a, st["reference_speed"], s, d, 1)
               for d in st.get("sizes") or [] for a in st.get("size_angles") or []
               for s in st.get("size_seeds") or st["seeds"]]
    points += [("sequence", a, st["reference_speed"], s, default_d, int(seq["impacts"]))
               for a in seq.get("angles") or [] for s in seq.get("seeds") or []]
    patch = {k: float(seq[k]) for k in SEQUENCE_PATCH if k in seq}
    runs, out = {}, []
    for role, angle, speed, seed, diameter, impacts in points:
        rid, cfg = impact_run(base, angle, speed, seed, diameter, impacts,
                              patch if role == "sequence" else {})
        runs.setdefault(rid, cfg)
        out.append({"role": role, "angle_deg": float(angle), "speed_m_s": float(speed),
                    "seed": int(seed), "grain_diameter_m": float(diameter), "impacts": impacts,
                    "run_id": rid})
    return {"settings": st, "runs": runs, "points": out}


def impact_run(base, angle, speed, seed, diameter, impacts=1, patch=None):
    """(run id, run config) of one impact run of the composed impact scene `base`."""
    # plain values of the scene's own keys: set directly, as Hydra would
    scene = {**base["scene"], "angle": float(angle), "speed": float(speed),
             "seed": int(seed), "grain_diameter": float(diameter), "impacts": int(impacts),
             **(patch or {})}
    cfg = {**base, "scene": scene}
    return run_id(cfg), {**physics(cfg), "case": {"name": "impact"}}


def study_plan(path):
    """The speed-vs-error study of a conf/study/*.yaml file:
    {"study": settings, "runs": {run_id: run_config},
     "points": [{variant, ladder, baseline, reference, angle_deg, run_id, overrides,
                 verification}],
     "verification": {verification_id: {"scene": name, "overrides": [...]}}}, where a
    point's `verification` maps each of the study's verification scenes to the run of
    that scene with the variant's numerics (see `numerics_overrides`). A variant of
    another scene than the study's (e.g. one grain instead of 1 % abrasive) names the
    finest run of that scene as its `reference`; its errors are taken against that run."""
    study = OmegaConf.to_container(OmegaConf.load(path), resolve=True)
    known_keys(study, STUDY_KEYS, "study")
    variants = study["variants"]
    for key in ("reference", "default"):
        if study[key] not in variants:
            raise ConfigError(f"study.{key}: allowed one of {sorted(variants)}, got {study[key]!r}")
    scenes = study.get("verification") or {}
    for scene, scene_overrides in scenes.items():
        if not (isinstance(scene_overrides, list) and scene_overrides
                and all(isinstance(o, str) for o in scene_overrides)):
            raise ConfigError(f"study.verification.{scene}: allowed a list of Hydra overrides "
                              f"(e.g. [scene=elastic_bar]), got {scene_overrides!r}")
    runs, points, checks = {}, [], {}
    for name, v in variants.items():
        known_keys(v, {"ladder", "baseline", "reference", "overrides"}, f"study.variants.{name}")
        reference = v.get("reference", study["reference"])
        baseline = v.get("baseline", reference)
        for key, value in (("reference", reference), ("baseline", baseline)):
            if value not in variants:
                raise ConfigError(f"study.variants.{name}.{key}: allowed one of "
                                  f"{sorted(variants)}, got {value!r}")
        cfgs = [compose_config(list(study["base"]) + list(v.get("overrides") or [])
                               + [f"scene.angle={angle}"])
                for angle in study["angles"]]
        verification = {}
        for scene, scene_overrides in scenes.items():
            overrides = list(scene_overrides) + numerics_overrides(
                cfgs[0]["sph"], scene_overrides, v.get("overrides") or [])
            vid = _verification_id(tuple(overrides))
            checks.setdefault(vid, {"scene": scene, "overrides": overrides})
            verification[scene] = vid
        for angle, cfg in zip(study["angles"], cfgs):
            rid = run_id(cfg)
            runs.setdefault(rid, run_config(cfg))
            points.append({"variant": name, "ladder": v["ladder"], "baseline": baseline,
                           "reference": reference, "angle_deg": float(angle), "run_id": rid,
                           "overrides": " ".join(v.get("overrides") or []),
                           "verification": verification})
    return {"study": study, "runs": runs, "points": points, "verification": checks}


# a variant's choices of the solids' formulation: its key, as sph.<key>, and the allowed
VARIANT_SPH_CHOICES = {"solid": SOLID_FORMULATIONS, "tl_gradient": TL_GRADIENTS}
TWO_SCALE_VARIANT_KEYS = {"grain_spacings", "process_dx", "process_dx_3d", "cfl",
                          *VARIANT_SPH_CHOICES, "overrides"}
LIBRARY_OVERRIDE_PREFIXES = ("scene.", "impact.")
BUDGET_KEYS = {"speed", "seeds", "default", "choices"}


def study_fidelity(path):
    """The fidelity a study's `base` overrides name."""
    base = OmegaConf.to_container(OmegaConf.load(path), resolve=True)["base"]
    return next(o.split("=", 1)[1] for o in base if o.startswith("fidelity="))


def two_scale_study_plan(path, fidelity):
    """The two-scale part of a study (its `two_scale` key): {"settings": {reference,
    default}, "variants": {name: {"overrides": Hydra overrides, "cfl": ..., "points":
    impact plan points}}, "runs": {run_id: impact run config}}. Each variant is the
    whole two-scale chain on case B: an impact library at its grain resolution and solid
    formulation (`solid`, `tl_gradient`: those sph keys), the calibration and the
    evolution on its cells and step."""
    study = OmegaConf.to_container(OmegaConf.load(path), resolve=True).get("two_scale") or {}
    known_keys(study, {"reference", "default", "variants", "error_budget"}, "study.two_scale")
    variants = study.get("variants") or {}
    for key in ("reference", "default"):
        if variants and study.get(key) not in variants:
            raise ConfigError(f"study.two_scale.{key}: allowed one of {sorted(variants)}, got "
                              f"{study.get(key)!r}")
    process = compose_config((f"fidelity={fidelity}",))["process"]
    out, runs = {}, {}
    for name, v in variants.items():
        known_keys(v or {}, TWO_SCALE_VARIANT_KEYS, f"study.two_scale.variants.{name}")
        overrides = tuple(f"fidelity.{k}={v[k]}" for k in ("grain_spacings", "process_dx",
                                                            "process_dx_3d") if k in (v or {}))
        for key, allowed in VARIANT_SPH_CHOICES.items():
            if key not in (v or {}):
                continue
            if v[key] not in allowed:
                raise ConfigError(f"study.two_scale.variants.{name}.{key}: allowed one of "
                                  f"{list(allowed)}, got {v[key]!r}")
            overrides += (f"sph.{key}={v[key]}",)
        overrides += _library_overrides(v or {}, f"study.two_scale.variants.{name}.overrides")
        library = impact_plan(fidelity, overrides)
        runs.update(library["runs"])
        out[name] = {"overrides": list(overrides),
                     "cfl": float((v or {}).get("cfl", process["cfl"])),
                     "points": library["points"], "settings": library["settings"]}
    budget = error_budget_plan(study.get("error_budget"), out, fidelity)
    runs.update(budget["runs"])
    return {"settings": {k: study.get(k) for k in ("reference", "default")},
            "variants": out, "runs": runs, "error_budget": budget}


def _library_overrides(variant, name):
    """A variant's own Hydra overrides of its library's impact runs (scene.* and impact.*
    keys: the patch, its boundary, the sequences' patch)."""
    extra = variant.get("overrides") or []
    if not (isinstance(extra, list) and all(
            isinstance(o, str) and "=" in o and o.startswith(LIBRARY_OVERRIDE_PREFIXES)
            for o in extra)):
        raise ConfigError(f"{name}: allowed a list of Hydra overrides of "
                          f"{' or '.join(p + '*' for p in LIBRARY_OVERRIDE_PREFIXES)} keys, "
                          f"got {extra!r}")
    return tuple(extra)


def error_budget_plan(budget, variants, fidelity):
    """V(alpha)'s error budget (a study's `two_scale.error_budget`): single impacts at one
    speed, every library angle and `seeds`, under the `default` two-scale variant and under
    each of `choices` ({choice: variant}): {"settings": {speed_m_s, seeds, criterion,
    default, choices}, "points": [{choice, variant, angle_deg, seed, run_id}], "runs":
    {run_id: config}}. Empty without the key. A point of a library shares its run."""
    if not budget:
        return {"settings": None, "points": [], "runs": {}}
    prefix = "study.two_scale.error_budget"
    known_keys(budget, BUDGET_KEYS, prefix)
    speed = number(budget, "speed", prefix, low=0, low_open=True)
    seeds = [int(s) for s in numbers(budget, "seeds", prefix, low=0, min_length=2)]
    if len(set(seeds)) != len(seeds) or any(s != int(s) for s in budget["seeds"]):
        raise ConfigError(f"{prefix}.seeds: allowed distinct whole numbers, got {budget['seeds']!r}")
    choices = budget.get("choices")
    if not (isinstance(choices, dict) and choices):
        raise ConfigError(f"{prefix}.choices: allowed {{choice: two-scale variant}}, got {choices!r}")
    chosen = {"default": budget.get("default"), **choices}
    for choice, variant in chosen.items():
        if variant not in variants:
            key = "default" if choice == "default" else f"choices.{choice}"
            raise ConfigError(f"{prefix}.{key}: allowed one of {sorted(variants)}, got {variant!r}")
    points, runs = [], {}
    for choice, variant in chosen.items():
        overrides = variants[variant]["overrides"]
        base = compose_config(("scene=impact", f"fidelity={fidelity}", *overrides))
        for angle in variants[variant]["settings"]["angles"]:
            for seed in seeds:
                rid, cfg = impact_run(base, angle, speed, seed, base["scene"]["grain_diameter"])
                runs.setdefault(rid, cfg)
                points.append({"choice": choice, "variant": variant, "angle_deg": float(angle),
                               "seed": seed, "run_id": rid})
    criterion = variants[chosen["default"]]["settings"]["criterion"]
    settings = {"speed_m_s": speed, "seeds": seeds, "criterion": criterion,
                "default": chosen["default"], "choices": dict(choices)}
    return {"settings": settings, "points": points, "runs": runs}


def numerics_overrides(sph, scene_overrides, overrides=()):
    """The overrides that give a verification scene (composed from `scene_overrides`)
    the numerics `sph` (a resolved sph group: a run's, whichever way it was chosen) and
    the settings in `overrides` of the materials the scene has. Spacing, duration, block
    and dimension leave the verification scenes as they are: their geometry is counted
    in particle layers, so they have no physical length."""
    scene = compose_config(tuple(scene_overrides))
    keep = [f"sph.{key}={_hydra_value(value)}" for key, value in sorted(sph.items())
            if value != scene["sph"][key]]
    materials = scene["scene"].get("materials") or {}
    for item in overrides:
        parts = item.split("=", 1)[0].split(".")
        if parts[:2] == ["scene", "materials"] and len(parts) > 2 and parts[2] in materials:
            keep.append(item)
    return keep


def awj_numerics_overrides(scene):
    """The overrides that run a verification scene with the numerics of the AWJ runs
    (the difference of the AWJ scene's `sph` group from the scene's own), so that
    `snakemake all` verifies the numerics behind its figures."""
    return numerics_overrides(compose_config(("scene=awj",))["sph"], (f"scene={scene}",))


def _hydra_value(value):
    return str(value).lower() if isinstance(value, bool) else str(value)


def _verification_id(overrides):
    """Variants that share numerics share a verification run."""
    return run_id(compose_config(overrides))
