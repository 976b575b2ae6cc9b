"""The tracked footprint's pieces in awjpipe.twoscale.footprint: strikes grouped into
direction classes, rebounds booked where they struck, a grain's direction as a jet angle, and the two-sample test that
compares tracked strikes with an AWJ run's few arrivals."""

import math

import numpy as np
import pytest

from awjpipe.twoscale.evolution import Grid, Hamiltonian, Jet, evolve
from awjpipe.twoscale.footprint import (across, attached_removal, silverman_bandwidth,
                                        strike_classes, strike_directions, two_sample_ks)
from awjpipe.twoscale.stages import _Constant


def test_a_strikes_direction_is_a_jet_angle():
    v = 100.0
    for angle in (30.0, 90.0, 135.0):
        a = math.radians(angle)
        assert strike_directions(-v * math.cos(a), -v * math.sin(a)) == pytest.approx(angle)


def test_strikes_fall_into_direction_classes_whose_profiles_add_up_to_the_strikes():
    """Two beams: 60 grains along 80 deg through x = +50 um, 40 along 100 deg through
    x = -50 um (spread 10 um across each); 100 grains were injected."""
    rng = np.random.default_rng(1)
    rows = []
    for n, angle, x0 in ((60, 80.0, 50e-6), (40, 100.0, -50e-6)):
        a = math.radians(angle)
        offsets = rng.normal(0.0, 10e-6, n)
        x = x0 + offsets / math.sin(a)                    # on z = 0
        rows.append((x, np.zeros(n), np.full(n, -300 * math.cos(a)),
                     np.full(n, -300 * math.sin(a))))
    x, z, vx, vz = (np.concatenate(c) for c in zip(*rows))
    volume = np.where(np.arange(100) < 60, 1.0, 2.0)
    classes = strike_classes(x, z, vx, vz, volume, 100, 90.0, 5.0, bandwidth=4e-6)
    by_angle = {c["angle_deg"]: c for c in classes}
    assert sorted(by_angle) == [80.0, 100.0]
    assert by_angle[80.0]["share"] == 0.6 and by_angle[100.0]["share"] == 0.4
    for angle, x0 in ((80.0, 50e-6), (100.0, -50e-6)):
        c = by_angle[angle]
        r, density = c["profile"]
        step = r[1] - r[0]
        assert density.sum() * step == pytest.approx(1.0)            # a density in r
        mean = (r * density).sum() * step
        assert mean == pytest.approx(across(x0, 0.0, angle), abs=4e-6)
        spread = math.sqrt(((r - mean) ** 2 * density).sum() * step)
        assert spread == pytest.approx(math.hypot(c["sigma_m"], 4e-6), rel=0.02)  # + kernel
        np.testing.assert_allclose(c["deltas"], 0.0, atol=1e-9)
    assert set(by_angle[100.0]["volumes"]) == {2.0}
    # one grid for every class
    assert np.array_equal(by_angle[80.0]["profile"][0], by_angle[100.0]["profile"][0])


def test_rebounds_booked_where_they_struck_remove_their_volume_on_any_slope():
    """30 rebounds of 1000 grains near x = -40 um removing 2e-15 m^3 each and 10 near
    x = +60 um removing 6e-15: the booked removal per grain per unit x integrates to
    their total over the grains, and a class straight down with that profile and a
    constant V sinks a tilted plane by eta q V profile t whatever its slope (on the
    section through the axis: q per m^2 there, the across-plane Gaussian's peak)."""
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.normal(-40e-6, 5e-6, 30), rng.normal(60e-6, 5e-6, 10)])
    removed = np.concatenate([np.full(30, 2e-15), np.full(10, 6e-15)])
    c = attached_removal(x, removed, 1000, bandwidth=3e-6)
    grid, density = c["profile"]
    step = grid[1] - grid[0]
    assert c["share"] == 0.04 and c["removal_m3"] == pytest.approx(removed.mean())
    per_grain = c["share"] * c["removal_m3"] * density
    assert per_grain.sum() * step == pytest.approx(removed.sum() / 1000)
    right = grid > 10e-6   # the removal, not the count, weighs each side
    assert per_grain[right].sum() / per_grain.sum() == pytest.approx(0.5, abs=1e-3)
    eta, rate, t = 0.7, 100.0, 2.0   # a few um deep: slopes stay below 89 deg
    jet = Jet(90.0, rate * c["share"], c["sigma_m"], profile=c["profile"])
    cells = Grid(np.linspace(-100e-6, 100e-6, 201))
    for slope in (0.0, 2.0, -5.0):
        h0 = slope * cells.x
        heights, _ = evolve(cells, [(jet, Hamiltonian(_Constant(c["removal_m3"]), 90.0))],
                            eta, [t], h0=h0)
        expected = (eta * rate * t * np.interp(cells.x, grid, per_grain)
                    / (math.sqrt(2.0 * math.pi) * c["sigma_m"]))
        np.testing.assert_allclose(h0 - heights[0], expected, rtol=1e-9,
                                   atol=1e-9 * expected.max())


def test_silverman_bandwidth_of_a_normal_sample():
    r = np.random.default_rng(2).normal(0.0, 1.0, 10000)
    assert silverman_bandwidth(r) == pytest.approx(0.9 * 10000 ** -0.2, rel=0.05)


def test_two_sample_ks_against_known_values():
    assert two_sample_ks([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]) == (0.0, 1.0)
    gap, p = two_sample_ks([1.0, 2.0, 3.0], [4.0, 5.0, 6.0])
    # D = 1; Q(lambda) with lambda = (sqrt(1.5) + 0.12 + 0.11 / sqrt(1.5)) D
    lam = math.sqrt(1.5) + 0.12 + 0.11 / math.sqrt(1.5)
    q = 2.0 * sum((-1) ** (k - 1) * math.exp(-2.0 * k * k * lam * lam) for k in range(1, 50))
    assert gap == 1.0 and p == pytest.approx(q) and p < 0.05
    rng = np.random.default_rng(0)
    same = two_sample_ks(rng.normal(size=2000), rng.normal(size=10))[1]
    shifted = two_sample_ks(rng.normal(size=2000), rng.normal(2.0, 1.0, size=10))[1]
    assert same > 0.05 > 1e-3 > shifted
    assert all(math.isnan(v) for v in two_sample_ks([], [1.0]))
