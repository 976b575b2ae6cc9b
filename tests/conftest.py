"""Shared fixtures: configs composed exactly as `awjpipe-run` composes them, and the
test-fidelity DAG run once on this machine (the pipeline and cluster tests read it).

The suite runs on every core through pytest-xdist (`-n auto --dist loadgroup` in
pyproject.toml). Tests that share one of this suite's session- or module-scoped
fixtures are put in one xdist group, so that one worker builds that fixture once."""

import os
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from awjpipe.config.compose import compose_config
from awjpipe.materials.library import load_material
from awjpipe.materials.library import MaterialConsistencyWarning

REPO = Path(__file__).resolve().parents[1]

# xdist's workers share the cores: an idle OpenMP worker that spins takes a core another
# worker's process needs (two 2-thread rings side by side: 43 ms a step each sleeping,
# 105 ms spinning; docs/decisions/0017). Set before any kernel loads libgomp.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")


@pytest.fixture
def compose():
    return compose_config


@pytest.fixture
def material():
    def load(name, overrides=None):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MaterialConsistencyWarning)
            return load_material(name, overrides)
    return load


def shared_fixtures(item):
    """The instances of this suite's session- and module-scoped fixtures a test uses:
    a session fixture by its name, a module fixture by its module and name (pytest's
    and plugins' fixtures have no baseid)."""
    module = item.nodeid.split("::")[0]
    return [name if defs[-1].scope == "session" else f"{module}::{name}"
            for name, defs in item._fixtureinfo.name2fixturedefs.items()
            if defs and defs[-1].baseid and defs[-1].scope in ("session", "module")]


def shared_fixture_groups(items):
    """{test: xdist group}: tests that share a fixture instance, directly or through a
    chain of tests (one uses the session's `pipeline` and a module's `study`, another
    only `study`), are one group, named by its sorted fixtures, so that one worker builds
    each instance once; a test that shares none is in no group."""
    parent = {}

    def root(key):
        while parent.setdefault(key, key) != key:
            key = parent[key]
        return key

    used = {item: shared_fixtures(item) for item in items}
    for keys in used.values():
        for a in keys:
            parent[root(a)] = root(keys[0])
    members = {}
    for key in list(parent):
        members.setdefault(root(key), []).append(key)
    return {item: "+".join(sorted(members[root(keys[0])])) for item, keys in used.items() if keys}


def pytest_collection_modifyitems(items):
    for item, group in shared_fixture_groups(items).items():
        item.add_marker(pytest.mark.xdist_group(group))


def snakemake(*args, timeout=600):
    proc = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=REPO,
                          capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def planned_jobs(text):
    """{rule: count} from the job-stats table of a dry run."""
    jobs = {}
    block = text.split("Job stats:")[-1]
    for line in block.splitlines():
        m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if m and m.group(1) != "total":
            jobs[m.group(1)] = int(m.group(2))
    return jobs


def working_copy(root):
    """A working folder for Snakemake (`snakemake -d`) with its own copy of conf/ and
    the rest of the repository linked, src/ included: a test may edit its configs while
    tests on other workers compose the repository's."""
    root.mkdir()
    for entry in REPO.iterdir():
        if entry.name not in (".git", ".snakemake", "results", "conf"):
            (root / entry.name).symlink_to(entry)
    shutil.copytree(REPO / "conf", root / "conf")
    return root


def workdir(cfg):
    """The working folder that `cfg` (a fixture's Snakemake arguments) runs in."""
    return Path(cfg[cfg.index("--directory") + 1])


@pytest.fixture(scope="session")
def pipeline(tmp_path_factory):
    """The whole DAG at the test fidelity (and the 3D run), local, on 2 cores, in a
    working copy (the tests that edit a config edit its copy)."""
    root = tmp_path_factory.mktemp("pipe")
    out = root / "results"
    cfg = ["--directory", str(working_copy(root / "work")),
           "--config", "fidelity=test", "verification=jh2_point", f"out={out}"]
    snakemake("all", "sph_3d", "--cores", "2", *cfg)
    return out, cfg
