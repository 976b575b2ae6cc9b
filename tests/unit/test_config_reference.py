"""config.reference: docs/config.md is generated from the configuration, is up to date,
and describes every key; a key without a description makes the check fail."""

from pathlib import Path

from awjpipe.config.reference import (allowed_for, checked_ranges, keys_of, reference,
                                      schema_allowed, sph_allowed, undescribed)

ROOT = Path(__file__).resolve().parents[2]

YAML = """# A header that describes the file.
# @package _global_
defaults:
  - schema
  - _self_
speed: 1.0e-5              # m/s: the traverse speed (a '#' here is text)
                           # and its continuation
# the comment block right above a key describes it
lean: across
label: "a # in quotes"     # quoted,
                           # and continued
part_m: [3.0e-3, 3.0e-3]
section:                   # what the section holds
  inner: 2                 # an inner key
  bare: 3
hydra:
  job: {chdir: false}
"""


def test_a_key_takes_its_line_its_continuation_or_the_block_above():
    keys = {k.name: k for k in keys_of(YAML)}
    assert list(keys) == ["speed", "lean", "label", "part_m", "section", "section.inner",
                          "section.bare"]
    assert keys["speed"].value == "1.0e-5"
    assert keys["speed"].description == ("m/s: the traverse speed (a '#' here is text) "
                                         "and its continuation")
    assert keys["lean"].description == "the comment block right above a key describes it"
    assert keys["label"].value == '"a # in quotes"' and keys["label"].description == "quoted, and continued"
    assert keys["part_m"].description == ""
    assert not keys["section"].leaf and keys["section.inner"].leaf
    assert keys["section.bare"].parent == "section"


def test_a_key_without_a_description_is_named(tmp_path):
    for group in ("sph", "scene", "fidelity", "material"):
        (tmp_path / group).mkdir()
    (tmp_path / "config.yaml").write_text("checkpoint:\n  every_s: 1   # s\n")
    (tmp_path / "scene" / "jet.yaml").write_text("name: jet\nspeed: 300.0   # m/s\nwidth: 2\n")
    assert undescribed(tmp_path) == ["scene/jet: width"]


def test_the_sph_group_states_the_range_its_validator_enforces():
    assert sph_allowed("cfl") == "a number in (0, 1]"
    assert sph_allowed("kernel") == "cubic_spline, wendland_c2"


CHECKED = """from awjpipe.checks import choice, integer, number, numbers
KINDS = {"b", "a"}


def layers(cfg, key, minimum=3, prefix="scene"):
    return integer(cfg, key, prefix, low=minimum)


def read(cfg, prefix="stage.inner"):
    pre = "stage.local"
    cfg, path = dict(cfg), "stage.path"
    return (number(cfg, "rate", "stage", low=0, high=90, low_open=True),
            integer(cfg, "count", prefix, low=1, high=2**4),
            numbers(cfg, "part", pre, low=0, low_open=True),
            choice(cfg, "kind", path, KINDS),
            number(cfg, "each", f"materials.{cfg['name']}", low=0),
            number(cfg, "bound", "stage", low=cfg["low"]),
            layers(cfg, "pulse"), layers(cfg, "width", minimum=8, prefix="stage"))


def _row(cfg, pre):
    for col, key in ((0, "x"), (1, "y")):
        number(cfg, key, pre, low=0)


def outer(cfg):
    pre = "stage.outer"
    _row(cfg, f"{pre}.row")
"""


def test_the_allowed_values_are_read_from_the_checks_that_read_the_key(tmp_path, monkeypatch):
    (tmp_path / "fakepkg").mkdir()
    (tmp_path / "fakepkg" / "__init__.py").write_text("")
    (tmp_path / "fakepkg" / "stage.py").write_text(CHECKED)
    monkeypatch.syspath_prepend(str(tmp_path))
    ranges = checked_ranges(tmp_path / "fakepkg")
    assert ranges == {"stage.rate": {"fakepkg.stage": "(0, 90]"},
                      "stage.inner.count": {"fakepkg.stage": "integers in [1, 16]"},
                      "stage.local.part": {"fakepkg.stage": "a list of numbers in (0, inf)"},
                      "stage.path.kind": {"fakepkg.stage": "a | b"},
                      "materials.*.each": {"fakepkg.stage": "[0, inf)"},
                      "scene.pulse": {"fakepkg.stage": "integers in [3, inf]"},
                      "stage.width": {"fakepkg.stage": "integers in [8, inf]"},
                      "stage.outer.row.x": {"fakepkg.stage": "[0, inf)"},
                      "stage.outer.row.y": {"fakepkg.stage": "[0, inf)"}}
    # a bound that only a run knows is left out, not guessed
    assert "stage.bound" not in ranges
    assert allowed_for("material", "zro2", "each", ranges) == "[0, inf)"
    assert allowed_for("stage", "x", "rate", ranges) == "(0, 90]"


def test_where_scenes_check_a_key_apart_each_option_states_its_own():
    ranges = checked_ranges()
    assert allowed_for("scene", "taylor", "speed", ranges) == "(0, 1000]"
    assert allowed_for("scene", "awj", "speed", ranges) == "(0, 2000]"
    assert allowed_for("scene", "awj", "angle", ranges) == "(0, 90]"
    assert allowed_for("process/path", "raster", "speed_m_s", ranges) == "(0, inf)"
    assert allowed_for("material", "zro2", "eos.kind", ranges) == "gruneisen | linear | polynomial"


def test_the_snakemake_config_states_what_its_schema_allows():
    assert schema_allowed({"type": "integer", "minimum": 0}) == "≥ 0"
    assert schema_allowed({"type": "string", "minimum": 0, "pattern": "^a$"}) == "matches `^a$`"
    assert schema_allowed({"oneOf": [{"type": "number", "exclusiveMinimum": 0},
                                      {"const": "auto"}]}) == "> 0 or auto"
    assert schema_allowed({"enum": ["full", "quick"]}) == "full | quick"


def test_every_key_of_the_configuration_is_described():
    assert undescribed() == []


def test_the_committed_reference_is_the_generated_one():
    """Regenerate with `python -m awjpipe.config.reference > docs/config.md`."""
    assert (ROOT / "docs" / "config.md").read_text() == reference(ROOT)
