"""A refactoring of the SPH core must leave short AWJ runs bitwise identical.

The digests in `awj_bitwise.json` are SHA-256 sums of every field of each run's last
snapshot, written by `python tests/verification/test_bitwise.py --write`. A change of
physics or numerics changes them on purpose: rewrite them in that commit and say so.

The file keeps one set of digests per machine type (the CPU as LLVM names it, and
numba's version), and `--write` replaces this machine's set only. The sets of the types
measured so far are equal (znver3, znver4, znver5), and so are the outputs of a build
for the generic x86-64 CPU (`NUMBA_CPU_NAME=generic`, docs/model.md): numba does not
contract or reorder floating-point operations by CPU. So a machine type without a set
of its own is held to that common set, exactly; a one-ulp change of a coefficient
changes it (the last test). Where numba's version differs from every set's, the test
is skipped with the reason, since a numba release may compile the sums otherwise.
"""

import hashlib
import json
import math
import sys
from pathlib import Path

import h5py
import llvmlite.binding
import numba
import pytest

from awjpipe.cli import run_scene
from awjpipe.config.compose import compose_config

REFERENCE = Path(__file__).with_name("awj_bitwise.json")
# every term of the step: the AWJ default (total-Lagrangian coating, frictionless; 10 %
# elastic grains, so grains strike, damage the coating and break its bonds), the
# updated-Lagrangian pair terms that the flow scene keeps, the plain numerics, and 3D
UPDATED = ["sph=corrected_frictionless"]
GRAINS_2D = ["hard=abrasive_10", "fidelity=test"]
PIT_3D = ["case=pit3d", "fidelity=test", "fidelity.duration_3d=5.0e-8"]
RUNS = {
    "2d_total_lagrangian_frictionless": GRAINS_2D,
    "2d_corrected_frictionless": [*GRAINS_2D, *UPDATED],
    "2d_default": ["case=B", "fidelity=test", "scene.angle=60", "sph=default"],
    "3d_total_lagrangian_frictionless": PIT_3D,
    "3d_corrected_frictionless": [*PIT_3D, *UPDATED],
}


def machine():
    return {"cpu": llvmlite.binding.get_host_cpu_name(), "numba": numba.__version__}


def digests(overrides, out):
    run_scene(compose_config(overrides), out)
    with h5py.File(Path(out) / "particles.h5") as f:
        last = f[sorted(k for k in f if k.startswith("snapshot_"))[-1]]
        return {name: hashlib.sha256(last[name][()].tobytes()).hexdigest()
                for name in sorted(last)}


def reference(name):
    """(digests of run `name`, whose they are): this machine type's, else the set of a
    machine type with this numba; skipped where there is none."""
    sets = json.loads(REFERENCE.read_text())["machines"]
    own = [s for s in sets if s["machine"] == machine()]
    if own and name in own[0]["runs"]:
        return own[0]["runs"][name], "this machine type's"
    same = [s for s in sets if s["machine"]["numba"] == numba.__version__ and name in s["runs"]]
    if not same:
        pytest.skip(f"no digests of {name} with numba {numba.__version__} (sets: "
                    f"{[s['machine'] for s in sets]}): write them at a commit known to be "
                    f"right (--write)")
    return same[-1]["runs"][name], (f"{same[-1]['machine']['cpu']}'s (this machine type, "
                                    f"{machine()['cpu']}, has none of its own)")


@pytest.mark.parametrize("name", sorted(RUNS))
def test_short_awj_run_is_bitwise_unchanged(name, tmp_path):
    expected, whose = reference(name)
    got = digests(RUNS[name], tmp_path)
    assert got == expected, f"{name} differs from {whose} digests in " + ", ".join(
        field for field in expected if got.get(field) != expected[field])


def test_a_one_ulp_change_of_a_coefficient_changes_the_digests(tmp_path):
    """What the guard can see: Monaghan's beta one ulp above 2 (the plain run's)."""
    expected, _ = reference("2d_default")
    beta = math.nextafter(2.0, 3.0)
    overrides = RUNS["2d_default"] + [f"sph.av_beta={beta!r}"]
    assert compose_config(overrides)["sph"]["av_beta"] == beta
    got = digests(overrides, tmp_path)
    assert {field for field in expected if got[field] != expected[field]} >= {
        "position", "velocity", "pressure", "density"}


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    from tempfile import TemporaryDirectory
    table = {}
    for key, overrides in RUNS.items():
        with TemporaryDirectory() as tmp:
            table[key] = digests(overrides, tmp)
    others = [s for s in json.loads(REFERENCE.read_text())["machines"]
              if s["machine"] != machine()]
    REFERENCE.write_text(json.dumps({"machines": [*others, {"machine": machine(),
                                                            "runs": table}]},
                                    indent=1, sort_keys=True) + "\n")
