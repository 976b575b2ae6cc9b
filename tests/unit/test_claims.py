"""The claim checks on synthetic profiles with known answers."""

import numpy as np
import xarray as xr

from awjpipe.analysis.claims import _crossing_row, crossings


def case_b(depths, x0=450e-6, d0=120e-6, shuffle=False):
    """Parabolic pits of the given depths, all through (+-x0, d0) unless d0 is None."""
    x = np.linspace(-2000e-6, 2000e-6, 801)
    heights, widths = [], []
    for depth in depths:
        half = x0 / np.sqrt(1 - d0 / depth) if d0 is not None else x0 * depth / 100e-6
        d = np.maximum(depth * (1 - (x / half) ** 2), 0.0)
        heights.append(-d)
        widths.append(2 * half)
    angles = np.array([30.0, 45.0, 60.0, 90.0])
    ds = xr.Dataset({"height_physical": (("snapshot", "run", "x"), np.array([heights])),
                     "width_physical_experiment": (("snapshot", "run"), np.array([widths]))},
                    coords={"x_experiment": ("x", x), "angle": ("run", angles)},
                    attrs={"depth_threshold_m": 10e-6})
    return ds.isel(run=[3, 0, 2, 1]) if shuffle else ds


def test_crossings_of_two_lines():
    x = np.linspace(-1, 1, 21)
    assert np.allclose(crossings(x, 1 + x, 1 - x, 0.0), [0.0])
    assert crossings(x, 1 + x, 1 - x, 5.0) == []        # outside the pit: not counted


def test_profiles_through_common_points_cross_there():
    # the paper's points, (700, 120) and (1600, 120) um, are +-450 um about their midpoint
    row = _crossing_row(case_b([150e-6, 200e-6, 300e-6, 400e-6], shuffle=True), "physical")
    assert row["verdict"] == "holds", row
    assert "(-450, 120)" in row["measured"] and "(450, 120)" in row["measured"]


def test_crossings_at_the_right_x_but_too_shallow_do_not_hold():
    row = _crossing_row(case_b([150e-6, 200e-6, 300e-6, 400e-6], d0=60e-6), "physical")
    assert row["verdict"] == "does not hold" and "(450, 60)" in row["measured"], row


def test_crossings_at_the_right_depth_but_too_close_together_do_not_hold():
    row = _crossing_row(case_b([150e-6, 200e-6, 300e-6, 400e-6], x0=140e-6), "physical")
    assert row["verdict"] == "does not hold" and "(140, 120)" in row["measured"], row
    row = _crossing_row(case_b([150e-6, 200e-6, 300e-6, 400e-6], x0=380e-6), "physical")
    assert row["verdict"] == "holds", row          # 70 um off: inside 25 % of 900 um


def test_nested_profiles_do_not_cross():
    # deeper and wider together: one pit contains the next, no crossings
    row = _crossing_row(case_b([150e-6, 200e-6, 300e-6, 400e-6], d0=None), "physical")
    assert row["verdict"] == "does not hold"
    assert "do not cross" in row["measured"]


def test_no_pit_is_reported_as_such():
    row = _crossing_row(case_b([5e-6, 150e-6, 200e-6, 300e-6], x0=100e-6, d0=1e-6), "physical")
    assert row["verdict"] == "does not hold" and "no pit deeper than 10 µm at 30 deg" in row["measured"]
