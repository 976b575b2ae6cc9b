"""The jet's path over the part, for a moving jet in the surface evolution
(`evolution.evolve(..., path=...)`): the centre of the footprint on the original
surface, (x_c(t), y_c(t)) [m], along straight legs between waypoints at a constant
traverse speed u [m/s] per leg.

A pass along x moves the jet in the plane of its inclination (the jet arrives from
+x: moving toward -x it leans forward, toward +x backward); a pass along y moves it
across that plane. A raster is N passes a step-over s apart, in one direction or
alternating, repeated over layers. The jet stays on while it steps over between
alternating passes; it is off on the way back to the next pass's start of a raster in
one direction, and between layers. The passes start and end where the caller puts
them (beyond the part, so that the turns are off it).
"""

import dataclasses
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class JetPath:
    """Waypoints: times t [s] (increasing), the centre's x, y [m] at them, and whether
    the jet is on along each leg (len(t) - 1)."""
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    on: np.ndarray

    def at(self, t):
        """The centre (x_c, y_c) [m] at time t [s], held at the ends."""
        return float(np.interp(t, self.t, self.x)), float(np.interp(t, self.t, self.y))

    def flowing(self, t):
        """Whether the jet is on at time t [s]: the state of the leg that starts at or
        before t (a time within round-off of a waypoint counts as on it)."""
        k = int(np.searchsorted(self.t, t + self._tolerance, side="right")) - 1
        return bool(0 <= k < self.on.size and self.on[k])

    def next_waypoint(self, t):
        """The first waypoint's time [s] after t, beyond round-off (inf past the end)."""
        later = self.t[self.t > t + self._tolerance]
        return float(later[0]) if later.size else math.inf

    @property
    def _tolerance(self):
        return 1e-12 * max(float(self.t[-1]), 1e-300)

    @property
    def duration(self):
        return float(self.t[-1] - self.t[0])

    @property
    def max_speed(self):
        """The fastest leg's speed [m/s] (0 for a jet that stays put)."""
        legs = np.hypot(np.diff(self.x), np.diff(self.y))
        return float(np.max(legs / np.diff(self.t))) if legs.size else 0.0


def _positive(value, name):
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name}: must be a number > 0, got {value!r}")
    return float(value)


def _through(points, on, speed):
    """A JetPath through the points [(x, y), ...] [m] at `speed` [m/s] from t = 0, the
    jet on along leg k where on[k]."""
    p, on = np.asarray(points, float), np.asarray(on, bool)
    lengths = np.hypot(*np.diff(p, axis=0).T)
    keep = lengths > 0.0   # a leg of no length (a pass ending where the next starts)
    p = p[np.concatenate([[True], keep])]
    return JetPath(np.concatenate([[0.0], np.cumsum(lengths[keep]) / speed]), p[:, 0],
                   p[:, 1], on[keep])


def straight_pass(speed, start, end):
    """One pass from `start` to `end` ((x, y) [m]) at `speed` [m/s]."""
    speed = _positive(speed, "speed")
    if tuple(start) == tuple(end):
        raise ValueError("a pass needs end != start")
    return _through([start, end], [True], speed)


def raster(speed, step_over, passes, start, length, along="y", alternate=True, layers=1):
    """`passes` passes of `length` [m] along `along` ('x' or 'y', toward + from `start`
    (x, y) [m]), each `step_over` [m] beyond the last in the other axis; alternating
    passes run back, otherwise the jet returns to the next pass's start. Later layers
    repeat the first's passes in the same order."""
    speed, step_over, length = (_positive(speed, "speed"), _positive(step_over, "step_over"),
                                _positive(length, "length"))
    for name, value in (("passes", passes), ("layers", layers)):
        if not (isinstance(value, int) and value >= 1):
            raise ValueError(f"{name}: must be an integer >= 1, got {value!r}")
    if along not in ("x", "y"):
        raise ValueError(f"along: allowed x or y, got {along!r}")
    points, on = [], []
    for _ in range(layers):
        for k in range(passes):
            a, b = (0.0, length) if not (alternate and k % 2) else (length, 0.0)
            for s in (a, b):
                offset = (s, k * step_over) if along == "x" else (k * step_over, s)
                points.append((start[0] + offset[0], start[1] + offset[1]))
            # the pass, then the step-over, or the way back (off, as between layers)
            on += [True, alternate and k < passes - 1]
    return _through(points, on[:-1], speed)


def trench_classes(classes, speed):
    """The classes of a pass along y (across the jets' plane) at `speed` [m/s] for the
    trench's cross-section in x: each class's rate times sqrt(2 pi) sigma_y / u, the
    across-plane width of its flux over the speed, so that the section evolved for
    n seconds under them is the trench after n passes, far from its ends. Each pass's
    dose is spread evenly over its second: the order of arrival within a pass and the
    slope along the pass are left out (measured in docs/two-scale.md, "A moving jet")."""
    speed = _positive(speed, "speed")
    out = []
    for jet, hamiltonian in classes:
        if not math.isfinite(jet.sigma):
            raise ValueError("trench_classes: a uniform flux has no width to pass over")
        width = jet.sigma if jet.sigma_y is None else jet.sigma_y
        out.append((dataclasses.replace(jet, rate=jet.rate * math.sqrt(2.0 * math.pi) * width
                                        / speed), hamiltonian))
    return out
