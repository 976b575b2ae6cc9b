"""Atomic file writes: write to a temporary name in the same folder, then rename,
so an interrupted run never leaves a file that looks complete."""

import json
import os
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_path(path):
    """Yield a temporary path beside `path`; rename it onto `path` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_json(path, obj):
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(obj, indent=2, sort_keys=True, default=float) + "\n")


def timing_path(data_path):
    """Where a data file's wall times go (`profiles.nc` -> `profiles.timing.json`): kept
    out of the data file itself, so two runs of the same inputs give identical bytes."""
    path = Path(data_path)
    return path.with_name(f"{path.stem}.timing.json")
