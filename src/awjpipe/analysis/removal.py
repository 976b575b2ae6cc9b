"""Removal criteria at the scale of one grain impact (docs/two-scale.md, sec.
"Removal per impact").

JH-2 material at D = 1 keeps a pressure-dependent fractured strength: it is rubble,
not void. So what one impact removes is a choice of criterion, and all of these are
reported, each as a volume (m^2 per metre of depth in 2D, m^3 in 3D):

- `fractured`: every coating particle at D = 1 (an upper bound);
- `rubble`: D = 1 coating joined to the free surface through D = 1 coating (links of
  1.5 spacings), the crater rubble that the water flushes (the default). The free
  surface is the top 1.5 spacings of each column of width dx, so rubble in a crater
  that earlier impacts deepened is still at the surface, and fracture that stress
  waves open deep in the block (at a clamped bottom) is not;
- `detached`: D = 1 coating that no chain of coating particles joins to the intact
  block (the profiles' physical criterion) and that moves away from the surface
  (upward velocity), plus coating that left through the outflow (a lower bound);
- `damage_weighted`: the damage-weighted volume, sum of D_i V_i.

A particle's volume is its nominal one, dx^dim.
"""

import numpy as np

from awjpipe.analysis.profiles import Snapshot, eroded_masks, link_graph
from awjpipe.sph.neighbours import cluster_labels

CRITERIA = ("fractured", "rubble", "detached", "damage_weighted")
DEFAULT_CRITERION = "rubble"
LINK_SPACINGS = 1.5


def rubble_mask(x, damage, dx):
    """Mask over the rows of x (coating particles, last axis up): D = 1 joined to the
    free surface through D = 1 particles."""
    broken = damage >= 1.0
    if not broken.any():
        return broken
    up = x.shape[1] - 1
    columns = np.floor(x[:, :-1] / dx).astype(np.int64)
    _, column = np.unique(columns, axis=0, return_inverse=True)
    column = column.ravel()
    top = np.full(column.max() + 1, -np.inf)
    np.maximum.at(top, column, x[:, up])
    at_surface = x[:, up] >= top[column] - LINK_SPACINGS * dx
    link = LINK_SPACINGS * dx
    order, xs, nbr, nnb = link_graph(x[broken], link)
    labels = np.empty(len(xs), np.int64)
    labels[order] = cluster_labels(xs, nbr, nnb, link)
    seeds = at_surface[broken]
    out = np.zeros(len(x), bool)
    out[np.nonzero(broken)[0]] = np.isin(labels, labels[seeds])
    return out


def removal_masks(x, v, damage, density, rho0, dx):
    """{criterion: mask over the coating particles} for the volume criteria (all but
    the outflow's share of `detached`); x, v (N, dim), last axis up."""
    dim = x.shape[1]
    snap = Snapshot(x, np.zeros(len(x), np.int64), damage, density, 0.0, dim, coating=0)
    _, detached = eroded_masks(snap, rho0, dx)
    return {"fractured": damage >= 1.0, "rubble": rubble_mask(x, damage, dx),
            "detached": detached & (v[:, -1] > 0.0)}


def removal_volumes(x, v, damage, density, rho0, dx, outflow_volume=0.0):
    """{criterion: volume} of one state of the coating (see the module docstring)."""
    cell = dx ** x.shape[1]
    masks = removal_masks(x, v, damage, density, rho0, dx)
    out = {name: float(mask.sum()) * cell for name, mask in masks.items()}
    out["detached"] += outflow_volume
    out["damage_weighted"] = float(np.clip(damage, 0.0, 1.0).sum()) * cell
    return out
