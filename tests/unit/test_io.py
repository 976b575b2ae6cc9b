"""Progress bar, density floor and atomic writes."""

import io

import numpy as np

from awjpipe.io.atomic import atomic_path
from awjpipe.io.progress import Progress
from awjpipe.materials.constitutive import update_state


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_shows_on_a_terminal_and_is_quiet_otherwise():
    tty, pipe = _Tty(), io.StringIO()
    for stream in (tty, pipe):
        bar = Progress(1.0e-6, label="run", stream=stream, min_interval=0.0)
        bar.update(0.5e-6, 100)
        bar.close()
    assert "50.0 %" in tty.getvalue() and "steps=100" in tty.getvalue()
    assert "eta=" in tty.getvalue()
    assert pipe.getvalue() == ""


def test_density_floor_holds_expanding_water(material):
    water = material("water")
    table = water.row[None, :].copy()
    rho = np.array([400.0, 1010.0])
    zeros = [np.zeros(2) for _ in range(7)]
    update_state(table, np.zeros(2, np.int32), rho, zeros[0], np.zeros((2, 3, 3)), *zeros[1:5],
                 zeros[5], zeros[6], False)
    assert rho[0] == 1000.0 and rho[1] == 1010.0


def test_interrupted_write_leaves_nothing_that_looks_complete(tmp_path):
    target = tmp_path / "run.json"
    try:
        with atomic_path(target) as tmp:
            tmp.write_text("{partial")
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        pass
    assert not target.exists() and list(tmp_path.iterdir()) == []
