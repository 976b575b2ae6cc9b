"""An installed awjpipe carries its Hydra configs: the wheel holds every file of conf/."""

import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_the_wheel_holds_every_config(tmp_path):
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(tmp_path),
                    str(REPO)], check=True, capture_output=True, timeout=300)
    (wheel,) = tmp_path.glob("awjpipe-*.whl")
    packaged = {n.removeprefix("awjpipe/") for n in zipfile.ZipFile(wheel).namelist()
                if n.startswith("awjpipe/conf/")}
    in_repo = {str(p.relative_to(REPO)) for p in (REPO / "conf").rglob("*.yaml")}
    assert in_repo and packaged == in_repo
