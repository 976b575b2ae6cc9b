"""The removal law of the impact library: the fit recovers known parameters from
synthetic data, the structure test chooses the table where the law does not fit, and
the table interpolates as documented."""

import math

import numpy as np
import pytest

from awjpipe.twoscale.footprint import abrasive_mass_flow, effective_removal, footprint
from awjpipe.twoscale.impact_law import (RemovalLaw, bootstrap, fit_power_law, power_law,
                                         residual_structure)

ANGLES = [15.0, 30.0, 45.0, 60.0, 75.0, 90.0]
SPEEDS = [240.0, 300.0, 360.0]


def synthetic(coef, noise, seeds=3, seed=0):
    rng = np.random.default_rng(seed)
    clean = power_law(coef, np.array(ANGLES)[:, None, None], np.array(SPEEDS)[None, :, None], 300.0)
    return clean * np.exp(rng.normal(0.0, noise, (len(ANGLES), len(SPEEDS), seeds)))


def test_fit_recovers_known_parameters_within_the_bootstrap_spread():
    truth = (math.log(2.0), 1.8, 7.0 / 3.0)
    samples = synthetic(truth, 0.05)
    coef = fit_power_law(ANGLES, SPEEDS, samples.mean(axis=-1), 300.0)
    draws = bootstrap(ANGLES, SPEEDS, samples, 300.0, 200)
    spread = draws.std(axis=0)
    assert np.all(np.abs(coef - truth) < 4.0 * spread)
    assert np.all(spread < [0.05, 0.2, 0.1])


def test_exact_data_fit_exactly_and_show_no_structure():
    truth = (math.log(0.5), 2.0, 3.0)
    samples = synthetic(truth, 0.0)
    coef = fit_power_law(ANGLES, SPEEDS, samples.mean(axis=-1), 300.0)
    np.testing.assert_allclose(coef, truth, atol=1e-10)
    mean_res, scatter = residual_structure(ANGLES, SPEEDS, samples, coef, 300.0)
    assert not np.any(np.abs(mean_res) > scatter)


def test_a_threshold_law_shows_structured_residuals():
    """V proportional to (sin alpha - 0.4)_+ plus a floor: a power law misses it by more
    than the seeds scatter at some angle, so `auto` chooses the table."""
    s = np.sin(np.radians(ANGLES))
    shape = 0.1 + np.maximum(s - 0.4, 0.0) ** 2
    samples = shape[:, None, None] * np.ones((1, len(SPEEDS), 3)) * (
        np.array(SPEEDS)[None, :, None] / 300.0) ** 2
    samples = samples * np.exp(np.random.default_rng(1).normal(0.0, 0.02, samples.shape))
    coef = fit_power_law(ANGLES, SPEEDS, samples.mean(axis=-1), 300.0)
    mean_res, scatter = residual_structure(ANGLES, SPEEDS, samples, coef, 300.0)
    assert np.any(np.abs(mean_res) > scatter)


def test_table_law_interpolates_and_vanishes_at_grazing_incidence():
    values = np.arange(1.0, 19.0).reshape(6, 3)
    law = RemovalLaw("table", (0.0, 2.0, 1.0), 300.0, ANGLES, SPEEDS, values)
    assert law(45.0, 300.0) == pytest.approx(values[2, 1])
    assert law(37.5, 270.0) == pytest.approx(0.25 * values[1:3, 0:2].sum())
    assert law(0.0, 300.0) == 0.0
    assert law(7.5, 300.0) == pytest.approx(0.5 * values[0, 1])
    # beyond the tabulated speeds: the fitted speed exponent (2 here)
    assert law(90.0, 720.0) == pytest.approx(values[5, 2] * 4.0)



def test_table_law_on_arrays_is_the_law_at_each_point():
    """The compiled table (`_table_law`) on broadcast arrays, at every point as the
    scalar calls of the documented interpolation; one speed tabulated: linear in angle
    only, scaled off that speed by the fitted exponent."""
    values = np.arange(1.0, 19.0).reshape(6, 3)
    law = RemovalLaw("table", (0.0, 2.0, 1.0), 300.0, ANGLES, SPEEDS, values)
    alpha = np.array([[-3.0, 0.0, 22.5, 90.0, 120.0]]).T      # clipped to [0, 90]
    speed = np.array([200.0, 240.0, 330.0, 400.0])
    grid = law(alpha, speed)
    assert grid.shape == (5, 4)
    for i, a in enumerate(alpha[:, 0]):
        for j, v in enumerate(speed):
            assert grid[i, j] == law(float(a), float(v))
    assert grid[2, 2] == pytest.approx(0.5 * (0.5 * (values[0, 1] + values[0, 2])
                                              + 0.5 * (values[1, 1] + values[1, 2])))
    one = RemovalLaw("table", (0.0, 2.0, 1.0), 300.0, ANGLES, SPEEDS[1:2], values[:, 1:2])
    assert one(52.5, 300.0) == pytest.approx(0.5 * (values[2, 1] + values[3, 1]))
    assert one(52.5, 150.0) == pytest.approx(0.5 * (values[2, 1] + values[3, 1]) / 4.0)

def test_abrasive_mass_flow_readings():
    area = math.pi * (200e-6) ** 2 / 4.0
    number = abrasive_mass_flow(0.01, "number", 300.0, 200e-6, 3420.0, 1000.0)
    assert number == pytest.approx(0.01 * 3420.0 * 300.0 * area)
    mass = abrasive_mass_flow(0.01, "mass", 300.0, 200e-6, 3420.0, 1000.0)
    # the abrasive's share of the jet's mass flow is the concentration
    phi = mass / (3420.0 * 300.0 * area)
    assert 3420.0 * phi / (3420.0 * phi + 1000.0 * (1.0 - phi)) == pytest.approx(0.01)


def test_footprint_falls_back_to_the_nozzle_without_arrivals():
    fp = footprint(np.zeros(2), np.full(2, 250.0), np.zeros(2), 300.0, 200e-6, min_arrivals=5)
    assert fp["source"].startswith("nozzle") and fp["sigma_m"] == pytest.approx(50e-6)
    r = np.random.default_rng(0).normal(10e-6, 40e-6, 400)
    fp = footprint(r, np.full(400, 250.0), np.zeros(400), 300.0, 200e-6, min_arrivals=5)
    assert fp["sigma_m"] == pytest.approx(40e-6, rel=0.1) and fp["r0_m"] == pytest.approx(10e-6, abs=5e-6)


def test_effective_removal_folds_angles_past_the_normal():
    law = RemovalLaw("power", (0.0, 0.0, 1.0), 300.0)   # V = sin(alpha)
    alpha, v = effective_removal(law, [300.0, 300.0], [10.0, -10.0])
    at_90 = v[np.argmin(np.abs(alpha - 90.0))]
    assert at_90 == pytest.approx(math.sin(math.radians(80.0)))
    alpha, v = effective_removal(law, [300.0], [0.0])
    np.testing.assert_allclose(v, np.sin(np.radians(alpha)))
