"""What a benchmark's numbers were measured on: the date, the CPU, the versions and the
commit, stored with them, since a number without its machine and day cannot be compared
(docs/performance.md compares only runs made side by side)."""

import datetime
import os
import platform
import subprocess
from pathlib import Path

import llvmlite.binding as llvm
import numba
import numpy as np

REPO = Path(__file__).resolve().parents[1]


def _cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _commit():
    proc = subprocess.run(["git", "-C", str(REPO), "describe", "--always", "--dirty"],
                          capture_output=True, text=True)
    return proc.stdout.strip() if proc.returncode == 0 else "unknown"


def measured_on():
    return {"date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
            "cpu": _cpu_model(), "logical_cpus": os.cpu_count(),
            "llvm_cpu": llvm.get_host_cpu_name(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__, "commit": _commit()}
