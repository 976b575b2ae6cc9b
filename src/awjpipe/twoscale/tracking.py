"""Point grains tracked through the jet's time-averaged water flow to the coating, with
rebound: the tracked footprint of the two-scale model (docs/footprint.md).

Equation of motion: Maxey and Riley (Phys. Fluids 26, 1983, 883) without the Basset
history term (small at these particle Reynolds numbers, and usually dropped) and
without gravity (g tau is about 1e-5 m/s):

    (rho_p + C_A phi rho_w) dv/dt = phi [ (3 rho_w C_d / 4 d) |u - v| (u - v)
                                          + (1 + C_A) rho_w Du/Dt ]

with C_A = 1/2 (a sphere's added mass), u and Du/Dt = (u . grad) u the water's
time-averaged velocity and acceleration (steady flow), and phi the time fraction the
water fills the point (a grain in air feels nothing). The drag's
f = C_d Re_p / 24, with Re_p = rho_w |u - v| d / mu, is one of:
- `stokes`: f = 1 (linear drag, Re_p << 1; the closed-form checks);
- `schiller_naumann`: f = 1 + 0.15 Re_p^0.687 below Re_p = 1000 (Schiller and Naumann
  1933), and C_d = 0.44 above (Newton's regime, to the drag crisis near 2e5); Clift,
  Grace and Weber, *Bubbles, Drops and Particles* (1978), tabulate both;
- `clift_gauvin`: C_d = 24/Re_p (1 + 0.15 Re_p^0.687) + 0.42 / (1 + 42500 Re_p^-1.16),
  one formula to Re_p = 3e5 (Clift and Gauvin 1970, in Clift, Grace and Weber 1978);
- `none`: no drag and no fluid force (straight flight; the nozzle footprint).

Integration: classical Runge-Kutta, the step a fraction of the grain's response time
tau = (rho_p + C_A phi rho_w) d^2 / (18 mu f phi) and of the time to cross a flow
cell. Strikes: the grain's centre reaches the surface z = h(x) (piecewise linear) at
`contact_radius` along the normal (d/2 for a finite grain; 0 for a point); the
crossing is found by bisection on the cubic Hermite interpolant of the step, so its
error is that of the integrator, not of the step. At a strike the velocity's normal
part reverses with e_n(alpha) and its tangential part keeps e_t(alpha), alpha the
incidence from the surface (tables, linear in alpha); the grain is tracked on until
it has struck `max_strikes` times, is slower than `cutoff_speed` after a strike,
leaves the flow's box or rests on the surface.
"""

import math

import numpy as np

from awjpipe.jit import njit, pjit, prange

DRAG_LAWS = ("none", "stokes", "schiller_naumann", "clift_gauvin")
ADDED_MASS = 0.5                 # C_A of a sphere
STOP_REASONS = ("strikes", "slow", "left", "rests", "time")
STEP_OF_TAU = 0.1                # RK4 step, fraction of the response time
STEP_OF_CELL = 0.25              # ... and of a flow cell's crossing time
BISECTIONS = 50


@njit
def drag_factor(law, re):
    """f = C_d Re_p / 24 (1 for Stokes drag)."""
    if law == 0:
        return 0.0
    if law == 1:
        return 1.0
    if law == 2:
        if re < 1000.0:
            return 1.0 + 0.15 * re**0.687
        return 0.44 * re / 24.0
    if re <= 0.0:
        return 1.0
    return 1.0 + 0.15 * re**0.687 + 0.0175 * re / (1.0 + 42500.0 * re**-1.16)


@njit
def _bilinear(field, x0, z0, cell, x, z):
    """field (nz, nx) at (x, z), cell-centred from (x0, z0); 0 outside."""
    nz, nx = field.shape
    fx = (x - x0) / cell
    fz = (z - z0) / cell
    if fx < 0.0 or fz < 0.0 or fx > nx - 1 or fz > nz - 1:
        return 0.0
    i = min(int(fx), nx - 2)
    j = min(int(fz), nz - 2)
    a, b = fx - i, fz - j
    return ((1 - a) * (1 - b) * field[j, i] + a * (1 - b) * field[j, i + 1]
            + (1 - a) * b * field[j + 1, i] + a * b * field[j + 1, i + 1])


@njit
def _rhs(x, z, vx, vz, d, flow, grid, phys):
    """(dv_x/dt, dv_z/dt, response time tau) of a grain of diameter d at (x, z)."""
    u_f, w_f, ax_f, az_f, phi_f = flow
    x0, z0, cell = grid
    law, rho_p, rho_w, mu, c_a, fluid_acc = phys
    phi = min(max(_bilinear(phi_f, x0, z0, cell, x, z), 0.0), 1.0)
    if phi <= 0.0 or law == 0:
        return 0.0, 0.0, math.inf
    u = _bilinear(u_f, x0, z0, cell, x, z)
    w = _bilinear(w_f, x0, z0, cell, x, z)
    rx, rz = u - vx, w - vz
    re = rho_w * math.sqrt(rx * rx + rz * rz) * d / mu
    k = 18.0 * mu * drag_factor(int(law), re) / (d * d)   # drag per volume per slip
    m = rho_p + c_a * phi * rho_w
    ax = phi * (k * rx + fluid_acc * (1.0 + c_a) * rho_w * _bilinear(ax_f, x0, z0, cell, x, z)) / m
    az = phi * (k * rz + fluid_acc * (1.0 + c_a) * rho_w * _bilinear(az_f, x0, z0, cell, x, z)) / m
    return ax, az, m / (phi * k)


@njit
def _segment(xs, x):
    """Index of the surface segment holding x (the end ones extend flat)."""
    n = xs.size
    if x <= xs[0]:
        return -1
    if x >= xs[n - 1]:
        return n - 1
    return np.searchsorted(xs, x) - 1


@njit
def _surface(xs, hs, x):
    """(h, dh/dx) of the piecewise-linear surface at x, flat beyond its ends."""
    k = _segment(xs, x)
    if k < 0:
        return hs[0], 0.0
    if k >= xs.size - 1:
        return hs[xs.size - 1], 0.0
    slope = (hs[k + 1] - hs[k]) / (xs[k + 1] - xs[k])
    return hs[k] + slope * (x - xs[k]), slope


@njit
def _gap(xs, hs, radius, x, z):
    h, s = _surface(xs, hs, x)
    return z - h - radius * math.sqrt(1.0 + s * s)


@njit
def _hermite(s, p0, v0, p1, v1, dt):
    """Cubic Hermite position and velocity at fraction s of a step."""
    s2, s3 = s * s, s * s * s
    p = ((2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * dt * v0
         + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * dt * v1)
    v = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * dt * v0
         + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * dt * v1) / dt
    return p, v


@pjit
def track_kernel(start, diameter, flow, grid, phys, surface, restitution, limits, out_t,
                 out_state, out_alpha, count, reason, final):
    """Track every grain (start: (N, 4) x, z, vx, vz) until it stops; strikes go to
    out_t (N, K) [s], out_state (N, K, 4) contact x, z and velocity before [m, m/s] and
    out_alpha (N, K) [deg]; count[i] strikes, reason[i] an index of STOP_REASONS,
    final[i] its time, x, z, vx and vz when it stopped."""
    xs, hs, radius_of_d = surface
    angles, e_n, e_t = restitution
    x_lo, x_hi, z_top, t_max, cutoff, dt_max = limits
    cell = grid[2]
    max_strikes = out_t.shape[1]
    for i in prange(start.shape[0]):
        d = diameter[i]
        radius = radius_of_d * d
        x, z, vx, vz = start[i, 0], start[i, 1], start[i, 2], start[i, 3]
        t = 0.0
        g0 = _gap(xs, hs, radius, x, z)
        k = 0
        why = 4
        while t < t_max:
            a1x, a1z, tau = _rhs(x, z, vx, vz, d, flow, grid, phys)
            speed = math.sqrt(vx * vx + vz * vz)
            dt = min(dt_max, STEP_OF_TAU * tau, t_max - t)
            if speed > 0.0:
                dt = min(dt, STEP_OF_CELL * cell / speed)
            h = 0.5 * dt
            a2x, a2z, _ = _rhs(x + h * vx, z + h * vz, vx + h * a1x, vz + h * a1z, d, flow,
                               grid, phys)
            b2x, b2z = vx + h * a1x, vz + h * a1z
            a3x, a3z, _ = _rhs(x + h * b2x, z + h * b2z, vx + h * a2x, vz + h * a2z, d, flow,
                               grid, phys)
            b3x, b3z = vx + h * a2x, vz + h * a2z
            b4x, b4z = vx + dt * a3x, vz + dt * a3z
            a4x, a4z, _ = _rhs(x + dt * b3x, z + dt * b3z, b4x, b4z, d, flow, grid, phys)
            x1 = x + dt / 6.0 * (vx + 2 * b2x + 2 * b3x + b4x)
            z1 = z + dt / 6.0 * (vz + 2 * b2z + 2 * b3z + b4z)
            vx1 = vx + dt / 6.0 * (a1x + 2 * a2x + 2 * a3x + a4x)
            vz1 = vz + dt / 6.0 * (a1z + 2 * a2z + 2 * a3z + a4z)
            g1 = _gap(xs, hs, radius, x1, z1)
            if g1 <= 0.0:
                if g0 <= 0.0:
                    why = 3   # stays on the surface: it rests there
                    break
                lo, hi = 0.0, 1.0
                for _ in range(BISECTIONS):
                    mid = 0.5 * (lo + hi)
                    px, _v = _hermite(mid, x, vx, x1, vx1, dt)
                    pz, _v = _hermite(mid, z, vz, z1, vz1, dt)
                    if _gap(xs, hs, radius, px, pz) > 0.0:
                        lo = mid
                    else:
                        hi = mid
                px, qx = _hermite(hi, x, vx, x1, vx1, dt)
                pz, qz = _hermite(hi, z, vz, z1, vz1, dt)
                _h, slope = _surface(xs, hs, px)
                norm = math.sqrt(1.0 + slope * slope)
                nx, nz = -slope / norm, 1.0 / norm
                vn = qx * nx + qz * nz
                speed = math.sqrt(qx * qx + qz * qz)
                alpha = math.degrees(math.asin(min(max(-vn / speed, -1.0), 1.0)))
                out_t[i, k] = t + hi * dt
                out_state[i, k, 0] = px - radius * nx
                out_state[i, k, 1] = pz - radius * nz
                out_state[i, k, 2] = qx
                out_state[i, k, 3] = qz
                out_alpha[i, k] = alpha
                k += 1
                if k == max_strikes:
                    why = 0
                    break
                en = np.interp(alpha, angles, e_n)
                et = np.interp(alpha, angles, e_t)
                tx, tz = qx - vn * nx, qz - vn * nz
                vx, vz = -en * vn * nx + et * tx, -en * vn * nz + et * tz
                x, z = px, pz
                t += hi * dt
                g0 = 0.0
                if math.sqrt(vx * vx + vz * vz) < cutoff:
                    why = 1
                    break
                continue
            x, z, vx, vz = x1, z1, vx1, vz1
            t += dt
            g0 = g1
            if x < x_lo or x > x_hi or (z > z_top and vz > 0.0):
                why = 2
                break
        count[i] = k
        reason[i] = why
        final[i, 0], final[i, 1], final[i, 2], final[i, 3], final[i, 4] = t, x, z, vx, vz


def fluid_acceleration(u, w, x, z):
    """Du/Dt = (u . grad) u of a steady field (nz, nx), by central differences (one
    sided at the edges); 0 where the field is undefined."""
    u0, w0 = np.nan_to_num(u), np.nan_to_num(w)
    out = []
    for f in (u0, w0):
        dfdz, dfdx = np.gradient(f, z, x)
        out.append(u0 * dfdx + w0 * dfdz)
    return out


class Flow:
    """A steady 2D water flow on a regular cell-centred grid (cell [m], fields (nz, nx)):
    velocity u, w [m/s], water fraction phi [1]; its acceleration follows from it."""

    def __init__(self, x, z, u, w, phi):
        self.x, self.z = np.asarray(x, float), np.asarray(z, float)
        self.cell = float(self.x[1] - self.x[0])
        if not np.allclose(np.diff(self.x), self.cell) or not np.allclose(np.diff(self.z),
                                                                          self.cell):
            raise ValueError("Flow: x and z must be one regular, square grid")
        phi = np.nan_to_num(np.asarray(phi, float))
        u = np.where(phi > 0, np.nan_to_num(u), 0.0)
        w = np.where(phi > 0, np.nan_to_num(w), 0.0)
        ax, az = fluid_acceleration(u, w, self.x, self.z)
        self.arrays = tuple(np.ascontiguousarray(a, float) for a in (u, w, ax, az, phi))

    @classmethod
    def from_dataset(cls, ds):
        return cls(ds["x"].values, ds["z"].values, ds["u"].values, ds["w"].values,
                   ds["water_fraction"].values)

    @classmethod
    def uniform(cls, u, w, x_range, z_range, cell):
        """A uniform stream (for the relaxation check)."""
        x = np.arange(x_range[0], x_range[1] + 0.5 * cell, cell)
        z = np.arange(z_range[0], z_range[1] + 0.5 * cell, cell)
        ones = np.ones((z.size, x.size))
        return cls(x, z, u * ones, w * ones, ones)

    @classmethod
    def stagnation(cls, a, x_range, z_range, cell):
        """The planar stagnation flow u = a x, w = -a z (a [1/s]) over a wall at z = 0."""
        x = np.arange(x_range[0], x_range[1] + 0.5 * cell, cell)
        z = np.arange(z_range[0], z_range[1] + 0.5 * cell, cell)
        X, Z = np.meshgrid(x, z)
        return cls(x, z, a * X, -a * Z, np.ones_like(X))

    @property
    def grid(self):
        return (float(self.x[0]), float(self.z[0]), self.cell)


def track(flow, start, diameter, *, rho_p, rho_w, mu, drag="schiller_naumann",
          fluid_acceleration=True, added_mass=ADDED_MASS, surface=None, contact_radius=0.5,
          restitution=((0.0, 90.0), (0.0, 0.0), (0.0, 0.0)), max_strikes=1,
          cutoff_speed=0.0, t_max=1e-4, dt_max=1e-8, box=None):
    """Track grains (start (N, 4): x, z, vx, vz [m, m/s]; diameter (N,) [m]) through
    `flow`. surface: (x [m], h [m]) points of the coating's surface (None: z = 0);
    contact_radius: of d (0.5: a sphere's contact; 0: a point); restitution: (incidence
    [deg], e_n, e_t) tables; box: (x_lo, x_hi, z_top) [m] the grain leaves by (default
    the flow's grid). Returns {t (N, K), x, z, vx, vz, alpha, count (N,), reason (N,),
    final (N, 5): t, x, z, vx, vz when it stopped}."""
    if drag not in DRAG_LAWS:
        raise ValueError(f"drag: allowed {DRAG_LAWS}, got {drag!r}")
    start = np.ascontiguousarray(start, float).reshape(-1, 4)
    n = start.shape[0]
    diameter = np.ascontiguousarray(np.broadcast_to(np.asarray(diameter, float), (n,)))
    xs, hs = (np.array([-1.0, 1.0]), np.zeros(2)) if surface is None else (
        np.ascontiguousarray(surface[0], float), np.ascontiguousarray(surface[1], float))
    angles, e_n, e_t = (np.ascontiguousarray(a, float) for a in restitution)
    if box is None:
        box = (flow.x[0], flow.x[-1], flow.z[-1])
    phys = (float(DRAG_LAWS.index(drag)), float(rho_p), float(rho_w), float(mu),
            float(added_mass), 1.0 if fluid_acceleration else 0.0)
    out_t = np.full((n, max_strikes), np.nan)
    out_state = np.full((n, max_strikes, 4), np.nan)
    out_alpha = np.full((n, max_strikes), np.nan)
    count = np.zeros(n, np.int64)
    reason = np.zeros(n, np.int64)
    final = np.zeros((n, 5))
    track_kernel(start, diameter, flow.arrays, flow.grid, phys, (xs, hs, float(contact_radius)),
                 (angles, e_n, e_t), (float(box[0]), float(box[1]), float(box[2]),
                                      float(t_max), float(cutoff_speed), float(dt_max)),
                 out_t, out_state, out_alpha, count, reason, final)
    return {"t": out_t, "x": out_state[..., 0], "z": out_state[..., 1],
            "vx": out_state[..., 2], "vz": out_state[..., 3], "alpha": out_alpha,
            "count": count, "reason": reason, "final": final}


INJECTIONS = ("gaussian", "disc")


def nozzle_grains(n, *, angle_deg, speed, diameter, standoff, median_d, geometric_sd,
                  divergence_deg=0.0, injection="gaussian", seed=1):
    """(start (n, 4), diameters (n,)) of grains leaving the nozzle exit, `standoff` [m]
    up the jet's axis from the origin, across the jet: `gaussian`, a Gaussian of standard
    deviation diameter / 4 (the nozzle footprint's round Gaussian jet, so that with
    drag off the strikes are that footprint), or `disc`, the in-plane coordinate of a
    uniform disc of the nozzle's `diameter` [m] (the same standard deviation, a hard
    edge). At the jet's speed [m/s] along its axis, tilted outward by divergence_deg / 2
    x (offset / radius) for a jet that spreads at that full angle, with log-normal
    diameters of that median [m] and geometric standard deviation (1 for one size)."""
    if injection not in INJECTIONS:
        raise ValueError(f"injection: allowed {INJECTIONS}, got {injection!r}")
    rng = np.random.default_rng(seed)
    if injection == "gaussian":
        s = 0.5 * rng.standard_normal(n)     # offsets in radii: sigma = diameter / 4
    else:
        u = rng.random(n)
        # inverse CDF of the disc's marginal, the semicircle: F(s) = 1/2 + (s sqrt(1 - s^2)
        # + asin s) / pi on [-1, 1], solved by bisection on all grains at once
        lo, hi = -np.ones(n), np.ones(n)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            low = 0.5 + (mid * np.sqrt(1.0 - mid * mid) + np.arcsin(mid)) / math.pi < u
            lo, hi = np.where(low, mid, lo), np.where(low, hi, mid)
        s = 0.5 * (lo + hi)
    sizes = median_d * np.exp(math.log(geometric_sd) * rng.standard_normal(n))
    a = math.radians(angle_deg)
    tilt = np.radians(0.5 * divergence_deg) * s
    direction = np.stack([-np.cos(a - tilt), -np.sin(a - tilt)], axis=1)
    normal = np.array([-math.sin(a), math.cos(a)])
    centre = standoff * np.array([math.cos(a), math.sin(a)])
    position = centre[None, :] + 0.5 * diameter * s[:, None] * normal[None, :]
    return np.hstack([position, speed * direction]), sizes
