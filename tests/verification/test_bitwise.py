"""A refactoring of the SPH core must leave short AWJ runs bitwise identical.

The digests in `awj_bitwise.json` are SHA-256 sums of every field of each run's last
snapshot, written by `python tests/verification/test_bitwise.py --write`. The 2D digests
were last rewritten in the commit where the pair passes came to evaluate each pair once
(2026-12-17), the 3D one where the 3D pair passes came to go by 6 colours of rows of
cells (2026-12-21): each time the sums are added in another order, so the last bits
changed. A change of physics or numerics changes them on purpose: rewrite them in that
commit and say so.
They hold for one machine type: numba compiles for the host CPU, and the libm variant
can depend on it, so the file keeps one set of digests for each machine type (the CPU as
LLVM names it, and numba's version) and `--write` replaces this machine's set only. On a
machine it has no set for, or a run its set lacks, the test is skipped with the reason.
Write a new machine's set at a commit whose outputs another machine's set has checked.
"""

import hashlib
import json
import sys
from pathlib import Path

import h5py
import llvmlite.binding
import numba
import pytest

from awjpipe.cli import run_scene
from awjpipe.config.compose import compose_config

REFERENCE = Path(__file__).with_name("awj_bitwise.json")
# every term of the pair loop: the AWJ default (corrected, frictionless; 10 % elastic
# grains, so grains strike and damage the coating), the plain numerics, and 3D
RUNS = {
    "2d_corrected_frictionless": ["hard=abrasive_10", "fidelity=test"],
    "2d_default": ["case=B", "fidelity=test", "scene.angle=60", "sph=default"],
    "3d_corrected_frictionless": ["case=pit3d", "fidelity=test", "fidelity.duration_3d=5.0e-8"],
}


def machine():
    return {"cpu": llvmlite.binding.get_host_cpu_name(), "numba": numba.__version__}


def digests(overrides, out):
    run_scene(compose_config(overrides), out)
    with h5py.File(Path(out) / "particles.h5") as f:
        last = f[sorted(k for k in f if k.startswith("snapshot_"))[-1]]
        return {name: hashlib.sha256(last[name][()].tobytes()).hexdigest()
                for name in sorted(last)}


@pytest.mark.parametrize("name", sorted(RUNS))
def test_short_awj_run_is_bitwise_unchanged(name, tmp_path):
    sets = json.loads(REFERENCE.read_text())["machines"]
    runs = [s["runs"] for s in sets if s["machine"] == machine()]
    if not runs:
        pytest.skip(f"digests written on {[s['machine'] for s in sets]}, this is {machine()}: "
                    f"write them here at a commit known to be right (--write)")
    if name not in runs[0]:
        pytest.skip(f"{machine()}'s digests have no {name}: its last rewrite was on "
                    f"another machine type")
    assert digests(RUNS[name], tmp_path) == runs[0][name]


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
