"""The grain tracker of the tracked footprint (awjpipe.twoscale.tracking) against
closed forms (docs/footprint.md, "Checks")."""

import math

import numpy as np
import pytest

from awjpipe.twoscale.footprint import strike_classes
from awjpipe.twoscale.tracking import STOP_REASONS, Flow, drag_factor, nozzle_grains, track

RHO_P, RHO_W, MU, D = 3420.0, 1000.0, 1.0e-3, 25.0e-6
TAU = RHO_P * D * D / (18.0 * MU)         # Stokes response time without added mass [s]
BARE = dict(rho_p=RHO_P, rho_w=RHO_W, mu=MU, fluid_acceleration=False, added_mass=0.0,
            contact_radius=0.0, dt_max=1.0)


def test_drag_laws_meet_at_their_limits():
    assert drag_factor(1, 123.0) == 1.0
    assert drag_factor(2, 0.0) == 1.0 and drag_factor(3, 0.0) == 1.0
    # Schiller-Naumann, and Newton's C_d = 0.44 above Re 1000 (f = C_d Re / 24)
    assert drag_factor(2, 100.0) == pytest.approx(1.0 + 0.15 * 100.0**0.687)
    assert drag_factor(2, 5000.0) == pytest.approx(0.44 * 5000.0 / 24.0)
    # Clift-Gauvin: C_d near 0.39-0.40 at Re 1e4 (Clift, Grace and Weber 1978, table 5.2)
    assert 0.38 < 24.0 * drag_factor(3, 1e4) / 1e4 < 0.42


@pytest.mark.parametrize("injection", ["gaussian", "disc"])
def test_without_drag_the_grains_fly_straight_to_the_nozzle_footprint(injection):
    """Drag off: every strike lies on the grain's straight line, at the jet's speed and
    angle; one direction class, at the jet's angle, whose spread is the nozzle
    footprint's D / 4 within its sampling error, and whose profile is the injection's:
    the nozzle footprint's Gaussian, or the disc's semicircle marginal."""
    angle, speed, nozzle = 60.0, 300.0, 200e-6
    start, d = nozzle_grains(4000, angle_deg=angle, speed=speed, diameter=nozzle,
                             standoff=400e-6, median_d=D, geometric_sd=1.0, injection=injection,
                             seed=3)
    flow = Flow.uniform(0.0, 0.0, (-1e-3, 1e-3), (-1e-4, 6e-4), 2e-5)
    out = track(flow, start, d, rho_p=RHO_P, rho_w=RHO_W, mu=MU, drag="none",
                contact_radius=0.0)
    x0, z0, vx, vz = start.T
    np.testing.assert_allclose(out["x"][:, 0], x0 - z0 * vx / vz, rtol=0, atol=1e-15)
    np.testing.assert_allclose(out["vx"][:, 0], vx, rtol=1e-13)   # the strike's Hermite
    np.testing.assert_allclose(out["vz"][:, 0], vz, rtol=1e-13)   # velocity, to round-off
    np.testing.assert_allclose(out["alpha"][:, 0], angle, rtol=0, atol=1e-9)
    bandwidth = 8e-6
    classes = strike_classes(out["x"][:, 0], out["z"][:, 0], out["vx"][:, 0], out["vz"][:, 0],
                             np.full(4000, 1.0), 4000, angle, 5.0, bandwidth=bandwidth)
    assert len(classes) == 1 and classes[0]["angle_deg"] == angle
    assert classes[0]["share"] == 1.0
    np.testing.assert_allclose(classes[0]["speeds"], speed, rtol=1e-13)
    np.testing.assert_allclose(classes[0]["deltas"], 0.0, atol=1e-9)
    sigma = nozzle / 4.0
    assert abs(classes[0]["sigma_m"] - sigma) < 3.0 * sigma / math.sqrt(2 * 4000)
    assert abs(classes[0]["r0_m"]) < 3.0 * sigma / math.sqrt(4000)
    r, density = classes[0]["profile"]
    R = nozzle / 2.0
    inside = np.abs(r) < 0.7 * R
    if injection == "gaussian":   # the kernel widens it: sigma^2 + bandwidth^2
        s2 = sigma**2 + bandwidth**2
        expected = np.exp(-0.5 * r[inside] ** 2 / s2) / math.sqrt(2.0 * math.pi * s2)
    else:
        expected = 2.0 * np.sqrt(R * R - r[inside] ** 2) / (math.pi * R * R)
        assert np.all(density[np.abs(r) > R + 5 * bandwidth] == 0.0)   # the hard edge
    assert np.max(np.abs(density[inside] / expected - 1.0)) < 0.2    # 4000 grains' noise


def test_stokes_drag_relaxes_exponentially_in_a_uniform_stream():
    """Released at rest at height H in a stream w = -W: v = -W (1 - e^(-t/tau)),
    z = H - W t + W tau (1 - e^(-t/tau)); strike time and speed against those."""
    W, H = 10.0, 1e-3
    flow = Flow.uniform(0.0, -W, (-1e-3, 1e-3), (-1e-4, 2e-3), 1e-4)
    out = track(flow, [[0.0, H, 0.0, 0.0]], D, drag="stokes", t_max=1.0, **BARE)
    exact = root(lambda t: H - W * t + W * TAU * (1.0 - math.exp(-t / TAU)), 0.0, 1.0)
    assert out["t"][0, 0] == pytest.approx(exact, rel=1e-6)
    assert out["vz"][0, 0] == pytest.approx(-W * (1.0 - math.exp(-exact / TAU)), rel=1e-6)
    assert exact > 1.5 * TAU   # the grain has relaxed well past its start


def root(f, lo, hi):
    """f's root in [lo, hi] (f(lo) > 0 > f(hi)), by bisection."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def test_newton_drag_relaxes_hyperbolically_in_a_uniform_stream():
    """C_d = 0.44 (Re_p > 1000 throughout): slip s = W / (1 + k W t), k = 3 rho_w C_d /
    (4 rho_p d), z = H - W t + ln(1 + k W t) / k."""
    W, H = 300.0, 0.8e-3
    k = 3.0 * RHO_W * 0.44 / (4.0 * RHO_P * D)
    flow = Flow.uniform(0.0, -W, (-1e-3, 1e-3), (-1e-4, 3e-3), 1e-4)
    out = track(flow, [[0.0, H, 0.0, 0.0]], D, drag="schiller_naumann", t_max=1.0, **BARE)
    exact = root(lambda t: H - W * t + math.log(1.0 + k * W * t) / k, 0.0, 1.0)
    slip = W / (1.0 + k * W * exact)
    assert RHO_W * slip * D / MU > 1000.0        # still in Newton's regime at the strike
    assert out["t"][0, 0] == pytest.approx(exact, rel=1e-6)
    assert -out["vz"][0, 0] == pytest.approx(W - slip, rel=1e-6)


def stagnation_axis(St, z0):
    """Strike time and speed of a grain on the axis of u = a x, w = -a z with linear
    drag, released at the flow's velocity: tau z'' + z' + a z = 0, St = a tau > 1/4."""
    a = St / TAU
    omega = math.sqrt(4.0 * St - 1.0) / (2.0 * TAU)
    A, B = z0, (-a * z0 + z0 / (2.0 * TAU)) / omega
    t = (math.atan2(-A, B) % math.pi) / omega       # first zero of A cos + B sin
    e = math.exp(-t / (2.0 * TAU))
    v = e * (-(A * math.cos(omega * t) + B * math.sin(omega * t)) / (2.0 * TAU)
             + omega * (B * math.cos(omega * t) - A * math.sin(omega * t)))
    return t, v


@pytest.mark.parametrize("St", [0.26, 1.0, 3.0])
def test_planar_stagnation_flow_linear_drag_strike_on_the_axis(St):
    z0 = 3e-4
    a = St / TAU
    flow = Flow.stagnation(a, (-2e-3, 2e-3), (-1e-5, 1e-3), 1e-5)
    out = track(flow, [[0.0, z0, 0.0, -a * z0]], D, drag="stokes", t_max=200 * TAU,
                box=(-1.0, 1.0, 1.0), **BARE)
    t, v = stagnation_axis(St, z0)
    assert out["count"][0] == 1
    assert out["t"][0, 0] == pytest.approx(t, rel=1e-6)
    assert out["vz"][0, 0] == pytest.approx(v, rel=1e-5)


def test_planar_stagnation_flow_linear_drag_off_axis_trajectory():
    """Across the flow, tau x'' + x' - a x = 0: x = c1 e^(r1 t) + c2 e^(r2 t), with
    r = (-1 +- sqrt(1 + 4 St)) / (2 tau); its value at the (axis) strike time."""
    St, z0, x0 = 1.0, 3e-4, 5e-5
    a = St / TAU
    flow = Flow.stagnation(a, (-2e-3, 2e-3), (-1e-5, 1e-3), 1e-5)
    out = track(flow, [[x0, z0, a * x0, -a * z0]], D, drag="stokes", t_max=200 * TAU,
                box=(-1.0, 1.0, 1.0), **BARE)
    t, _ = stagnation_axis(St, z0)
    r1, r2 = ((-1.0 + s * math.sqrt(1.0 + 4.0 * St)) / (2.0 * TAU) for s in (1, -1))
    c1 = (a * x0 - r2 * x0) / (r1 - r2)
    c2 = x0 - c1
    assert out["t"][0, 0] == pytest.approx(t, rel=1e-6)
    assert out["x"][0, 0] == pytest.approx(c1 * math.exp(r1 * t) + c2 * math.exp(r2 * t), rel=1e-6)
    assert out["vx"][0, 0] == pytest.approx(c1 * r1 * math.exp(r1 * t)
                                            + c2 * r2 * math.exp(r2 * t), rel=1e-5)


def test_planar_stagnation_flow_critical_stokes_number_is_a_quarter():
    """Below St = 1/4 a grain on the axis approaches the wall and never reaches it."""
    z0 = 3e-4
    found = {}
    for St in (0.24, 0.26):
        a = St / TAU
        flow = Flow.stagnation(a, (-2e-3, 2e-3), (-1e-5, 1e-3), 1e-5)
        out = track(flow, [[0.0, z0, 0.0, -a * z0]], D, drag="stokes", t_max=100 * TAU,
                    box=(-1.0, 1.0, 1.0), **BARE)
        found[St] = (out["count"][0], STOP_REASONS[out["reason"][0]], out["final"][0, 2])
    assert found[0.24][:2] == (0, "time") and 0.0 < found[0.24][2] < 1e-3 * z0
    assert found[0.26][:2] == (1, "strikes")


def test_a_neutrally_buoyant_grain_follows_the_water_only_with_its_acceleration():
    """rho_p = rho_w, released at the water's velocity: (1 + C_A) rho_w dv/dt =
    (1 + C_A) rho_w Du/Dt, so it moves with the water, x = x0 e^(a t), z = z0 e^(-a t).
    Without the fluid-acceleration term it lags behind."""
    a, x0, z0 = 2e5, 1e-4, 3e-4
    flow = Flow.stagnation(a, (-2e-3, 2e-3), (-1e-5, 1e-3), 5e-6)
    t_end = 2.5 / a   # x grows to 1.2 mm, inside the grid
    kw = dict(rho_p=RHO_W, rho_w=RHO_W, mu=MU, drag="schiller_naumann", contact_radius=0.0,
              t_max=t_end, box=(-1.0, 1.0, 1.0))
    follows = track(flow, [[x0, z0, a * x0, -a * z0]], D, **kw)["final"][0]
    assert follows[0] == pytest.approx(t_end)
    assert follows[1] == pytest.approx(x0 * math.exp(a * t_end), rel=1e-6)
    assert follows[2] == pytest.approx(z0 * math.exp(-a * t_end), rel=1e-6)
    lags = track(flow, [[x0, z0, a * x0, -a * z0]], D, fluid_acceleration=False, **kw)["final"][0]
    assert lags[1] < 0.9 * x0 * math.exp(a * t_end)


def test_rebound_keeps_e_t_of_the_tangential_and_reverses_e_n_of_the_normal_velocity():
    """No water (free flight): a grain strikes z = 0 at 40 deg and leaves with
    (e_t v_t, -e_n v_n); the restitution tables are linear in the incidence."""
    flow = Flow(np.linspace(-1e-3, 1e-3, 11), np.linspace(-2e-4, 1e-3, 7), np.zeros((7, 11)),
                np.zeros((7, 11)), np.zeros((7, 11)))
    v = 100.0 * np.array([-math.cos(math.radians(40.0)), -math.sin(math.radians(40.0))])
    table = ((0.0, 90.0), (0.8, 0.2), (0.9, 0.5))       # e_n, e_t linear in alpha
    out = track(flow, [[2e-4, 2e-4, *v]], D, rho_p=RHO_P, rho_w=RHO_W, mu=MU, drag="none",
                contact_radius=0.0, restitution=table, max_strikes=3)
    e_n, e_t = 0.8 - 0.6 * 40.0 / 90.0, 0.9 - 0.4 * 40.0 / 90.0
    assert out["alpha"][0, 0] == pytest.approx(40.0)
    assert out["count"][0] == 1 and STOP_REASONS[out["reason"][0]] == "left"
    np.testing.assert_allclose(out["final"][0, 3:], [e_t * v[0], -e_n * v[1]], rtol=1e-12)


def test_a_grain_falling_into_a_45_degree_v_pit_strikes_both_walls():
    """Elastic (e = 1) in a V of 45 deg walls: falling straight down onto the left wall
    it leaves horizontally and strikes the right wall at the mirror point, both at 45
    deg; the contact offset (radius along the normal) shifts the strike points."""
    flow = Flow(np.linspace(-1e-3, 1e-3, 11), np.linspace(-1e-3, 1e-3, 11), np.zeros((11, 11)),
                np.zeros((11, 11)), np.zeros((11, 11)))
    surface = (np.array([-5e-4, 0.0, 5e-4]), np.array([0.0, -5e-4, 0.0]))
    elastic = ((0.0, 90.0), (1.0, 1.0), (1.0, 1.0))
    out = track(flow, [[-2e-4, 5e-4, 0.0, -50.0]], 0.0, rho_p=RHO_P, rho_w=RHO_W, mu=MU,
                drag="none", surface=surface, contact_radius=0.0, restitution=elastic,
                max_strikes=2)
    assert out["count"][0] == 2 and STOP_REASONS[out["reason"][0]] == "strikes"
    np.testing.assert_allclose(out["x"][0], [-2e-4, 2e-4], rtol=1e-9)
    np.testing.assert_allclose(out["z"][0], [-3e-4, -3e-4], rtol=1e-9)
    np.testing.assert_allclose(out["alpha"][0], [45.0, 45.0], rtol=1e-9)
    np.testing.assert_allclose(out["vx"][0, 1], 50.0, rtol=1e-12)
