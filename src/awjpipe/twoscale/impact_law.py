"""The removal per grain impact as a function of the local impact angle and speed,
V(alpha, v), fitted to the impact library (docs/two-scale.md, "Rate law").

Named law (the brittle normal-velocity form; Buijs and Pasmans, Wear 184, 1995, find
k close to 7/3 for alumina on glass):

    V = V90 (v / v_ref)^n sin^k(alpha)

fitted by least squares on log V of the seed means (points with no removal are left
out of the log fit and named), with bootstrap uncertainties from resampling the
seeds of every point. Where its residuals are structured (the mean log residual at an
angle beyond twice that angle's seed scatter, floored at 10 %), the tabulated law is
the fallback: bilinear in (alpha, v) on the seed means, linear to 0 at alpha = 0 below
the smallest angle, and the fitted speed exponent beyond the speeds tabulated.
"""

import math

import numpy as np

from awjpipe.jit import njit

LAWS = ("power", "table", "auto")
STRUCTURE_FLOOR = 0.10   # log-residual floor of the structure test (10 %)


def fit_power_law(angles_deg, speeds, values, v_ref):
    """(ln V90, n, k) of log V = ln V90 + n ln(v / v_ref) + k ln sin(alpha) from points
    with V > 0; values (angle, speed) of seed means."""
    a, v = np.meshgrid(np.radians(angles_deg), np.asarray(speeds, float), indexing="ij")
    y = np.asarray(values, float)
    ok = np.isfinite(y) & (y > 0)
    if ok.sum() < 3 or np.unique(a[ok]).size < 2 or np.unique(v[ok]).size < 2:
        raise ValueError(f"the power law needs removal at >= 2 angles and >= 2 speeds, got "
                         f"{int(ok.sum())} points with V > 0")
    design = np.column_stack([np.ones(ok.sum()), np.log(v[ok] / v_ref), np.log(np.sin(a[ok]))])
    coef, *_ = np.linalg.lstsq(design, np.log(y[ok]), rcond=None)
    return coef


def power_law(coef, alpha_deg, speed, v_ref):
    ln_v90, n, k = coef
    s = np.sin(np.radians(np.clip(alpha_deg, 0.0, 90.0)))
    return np.exp(ln_v90) * (np.asarray(speed, float) / v_ref) ** n * s**k


def r_squared(observed, predicted):
    observed, predicted = np.asarray(observed, float), np.asarray(predicted, float)
    ss_tot = float(((observed - observed.mean()) ** 2).sum())
    return 1.0 - float(((observed - predicted) ** 2).sum()) / ss_tot if ss_tot > 0 else math.nan


def bootstrap(angles_deg, speeds, samples, v_ref, draws, seed=0):
    """Parameter draws (draws, 3) from refits to seed-resampled means; samples
    (angle, speed, seed). Draws whose data leave too few points with V > 0 are skipped."""
    rng = np.random.default_rng(seed)
    samples = np.asarray(samples, float)
    n_seed = samples.shape[-1]
    out = []
    for _ in range(draws):
        pick = rng.integers(0, n_seed, size=samples.shape)
        means = np.take_along_axis(samples, pick, axis=-1).mean(axis=-1)
        try:
            out.append(fit_power_law(angles_deg, speeds, means, v_ref))
        except ValueError:
            continue
    return np.array(out).reshape(-1, 3)


def residual_structure(angles_deg, speeds, samples, coef, v_ref):
    """Per angle: (mean log residual of the seed means over the speeds, the scatter it is
    tested against); structured where |mean| exceeds the scatter at some angle."""
    samples = np.asarray(samples, float)
    means = samples.mean(axis=-1)
    pred = power_law(coef, np.asarray(angles_deg, float)[:, None], np.asarray(speeds)[None, :],
                     v_ref)
    with np.errstate(divide="ignore", invalid="ignore"):
        log_res = np.where(means > 0, np.log(means / pred), np.nan)
        rel_sd = samples.std(axis=-1, ddof=1) / means if samples.shape[-1] > 1 else 0 * means
    mean_res = np.nanmean(log_res, axis=1)
    scatter = np.maximum(2.0 * np.nanmean(rel_sd, axis=1) / math.sqrt(samples.shape[-1]),
                         STRUCTURE_FLOOR)
    return mean_res, scatter


class RemovalLaw:
    """V(alpha, v) [any volume unit of the values], by the power law or the table."""

    def __init__(self, kind, coef, v_ref, angles_deg=None, speeds=None, table=None):
        if kind not in ("power", "table"):
            raise ValueError(f"law: allowed power or table, got {kind!r}")
        self.kind, self.coef, self.v_ref = kind, np.asarray(coef, float), float(v_ref)
        self.angles = None if angles_deg is None else np.asarray(angles_deg, float)
        self.speeds = None if speeds is None else np.asarray(speeds, float)
        self.values = None if table is None else np.asarray(table, float)

    def __call__(self, alpha_deg, speed):
        alpha, speed = np.broadcast_arrays(np.clip(np.asarray(alpha_deg, float), 0.0, 90.0),
                                           np.asarray(speed, float))
        if self.kind == "power":
            return power_law(self.coef, alpha, speed, self.v_ref)
        a_grid = np.concatenate([[0.0], self.angles])
        columns = np.vstack([np.zeros(len(self.speeds)), self.values])
        return _table_law(alpha.ravel(), speed.ravel(), a_grid, columns, self.speeds,
                          float(self.coef[1])).reshape(alpha.shape)


@njit
def _table_law(alpha, speed, a_grid, columns, speeds, exponent):
    """The tabulated law at each (alpha, speed): linear in alpha on a_grid (columns: one
    per speed), then linear in speed between the two columns around it, clamped to the
    speeds tabulated and scaled beyond them by the fitted speed exponent."""
    out = np.empty(alpha.size)
    last = speeds.size - 1
    for p in range(alpha.size):
        v_in = min(max(speed[p], speeds[0]), speeds[last])
        j, w = 0, 0.0
        if last > 0:
            j = min(_interval(speeds, v_in), last - 1)
            w = (v_in - speeds[j]) / (speeds[j + 1] - speeds[j])
        value = _column(alpha[p], a_grid, columns, j)
        if last > 0:
            value = value * (1.0 - w) + _column(alpha[p], a_grid, columns, j + 1) * w
        out[p] = value if speed[p] == v_in else value * (speed[p] / v_in) ** exponent
    return out


@njit
def _column(a, a_grid, columns, j):
    """np.interp(a, a_grid, columns[:, j])."""
    top = a_grid.size - 1
    if a <= a_grid[0]:
        return columns[0, j]
    if a >= a_grid[top]:
        return columns[top, j]
    i = _interval(a_grid, a)
    slope = (columns[i + 1, j] - columns[i, j]) / (a_grid[i + 1] - a_grid[i])
    return slope * (a - a_grid[i]) + columns[i, j]


@njit
def _interval(grid, value):
    """The last i with grid[i] <= value (0 below grid[0]), by a scan: the tables are short."""
    i = 0
    while i + 1 < grid.size and grid[i + 1] <= value:
        i += 1
    return i
