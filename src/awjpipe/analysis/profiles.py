"""Pit profiles from particle snapshots (paper sec. 3): the height of the remaining
coating along x through the jet axis, and the quantities read off it.

Two criteria decide which coating particles are eroded, and both are reported:
- paper: a coating particle whose density is below its initial density
  (times 1 - density_tolerance) is eroded (paper sec. 2.3);
- physical: a particle that is fully damaged (D = 1) and detached from the intact
  block: the block is the largest connected set of coating particles with D < 1
  (links shorter than 1.5 dx; where none is intact, the largest connected set of
  all coating particles), and a particle is attached when a chain of coating
  particles links it to the block (rubble resting in the pit stays attached).
Particles that left through the outflow are eroded under both (run.json books them).

From the surface height h(x) (top face of the highest remaining particle in each
column of width dx; 0 is the original surface) the depth is d(x) = max(-h, 0) and:
maximum depth, x of the deepest point, width where d exceeds the threshold
(linear interpolation between columns), eroded cross-section left and right of the
jet axis (x < 0 and x > 0; the jet arrives from +x) and their ratio right/left.
"""

from dataclasses import dataclass

import numpy as np

from awjpipe.sph.neighbours import CellGrid, cluster_labels, neighbour_list


@dataclass
class Snapshot:
    position: np.ndarray   # (N, 3) m, last used axis vertical
    material: np.ndarray
    damage: np.ndarray
    density: np.ndarray
    time: float
    dim: int
    coating: int           # index of the coating's material (particles.h5 names it)


def link_graph(x, link):
    """Points sorted by cell, with their neighbours within `link`: (order, xs, nbr, nnb)."""
    grid = CellGrid(x, link)
    xs = np.ascontiguousarray(x[grid.order])
    nbr, nnb = neighbour_list(xs, grid, link, 32 if x.shape[1] == 2 else 128)
    return grid.order, xs, nbr, nnb


def eroded_masks(snap, rho0, dx, density_tolerance=0.0):
    """Boolean masks over the coating particles: (paper, physical)."""
    coat = snap.material == snap.coating
    x = snap.position[coat, : snap.dim]
    dmg = snap.damage[coat]
    paper = snap.density[coat] < rho0 * (1.0 - density_tolerance)
    link = 1.5 * dx
    order, xs, nbr, nnb = link_graph(x, link)
    intact = dmg[order] < 1.0
    everything = cluster_labels(xs, nbr, nnb, link)
    if intact.any():
        # the intact block: largest component of the intact-intact links ...
        only_intact = nbr.copy()
        for i in range(len(xs)):
            row = only_intact[i, : nnb[i]]
            row[~(intact[i] & intact[row])] = i   # a self-link joins nothing
        labels = cluster_labels(xs, only_intact, nnb, link)
        ids, counts = np.unique(labels[intact], return_counts=True)
        seed = np.nonzero((labels == ids[np.argmax(counts)]) & intact)[0][0]
    else:
        # a coating fractured everywhere (e.g. from the start): the block is its
        # largest connected piece
        ids, counts = np.unique(everything, return_counts=True)
        seed = np.nonzero(everything == ids[np.argmax(counts)])[0][0]
    # ... and whatever touches it through any chain of coating particles
    attached = everything == everything[seed]
    physical = np.empty(len(xs), bool)
    physical[order] = (dmg[order] >= 1.0) & ~attached
    return paper, physical


def surface_profile(x_col, z_col, remaining, x_edges, dx, floor):
    """Surface height per column [m]: top face of the highest remaining particle;
    `floor` where a column has none left."""
    height = np.full(len(x_edges) - 1, floor)
    idx = np.digitize(x_col, x_edges) - 1
    ok = remaining & (idx >= 0) & (idx < len(height))
    np.maximum.at(height, idx[ok], z_col[ok] + 0.5 * dx)
    return height


def pit_metrics(x_centres, depth, threshold):
    """Numbers read off a depth profile d(x) >= 0 [m]."""
    dx = x_centres[1] - x_centres[0]
    k = int(np.argmax(depth))
    deepest = np.nonzero(depth >= depth[k] * (1 - 1e-12))[0]
    left, right = k, k
    while left > 0 and depth[left - 1] > threshold:
        left -= 1
    while right < len(depth) - 1 and depth[right + 1] > threshold:
        right += 1
    if depth[k] > threshold:
        def crossing(i_out, i_in):
            d0, d1 = depth[i_out], depth[i_in]
            return x_centres[i_out] + (threshold - d0) / (d1 - d0) * (x_centres[i_in] - x_centres[i_out])
        x_l = crossing(left - 1, left) if left > 0 else x_centres[0] - 0.5 * dx
        x_r = crossing(right + 1, right) if right < len(depth) - 1 else x_centres[-1] + 0.5 * dx
        width = x_r - x_l
    else:
        width = 0.0
    area_left = float(depth[x_centres < 0].sum() * dx)
    area_right = float(depth[x_centres > 0].sum() * dx)
    return {"max_depth": float(depth[k]), "x_deepest": float(x_centres[deepest].mean()),
            "width": float(width), "eroded_area_left": area_left,
            "eroded_area_right": area_right,
            "right_left_ratio": area_right / area_left if area_left > 0 else float("nan")}


def extract(snap, rho0, dx, block_width, block_depth, threshold, density_tolerance=0.0,
            particle_mass=None):
    """Profiles and metrics for both criteria from one snapshot.

    Returns {criterion: {"height": array, "depth": array, metrics...}}, x centres,
    and, in 3D, top views on the (x, y) columns (physical criterion): the depth map
    and the surface damage (largest D within 1.5 spacings of the column's top)."""
    coat = snap.material == snap.coating
    pos = snap.position[coat]
    up = snap.dim - 1
    paper, physical = eroded_masks(snap, rho0, dx, density_tolerance)
    half = 0.5 * block_width
    edges = np.arange(-half, half + 0.5 * dx, dx)
    centres = 0.5 * (edges[:-1] + edges[1:])
    section = np.ones(len(pos), bool) if snap.dim == 2 else np.abs(pos[:, 1]) <= dx
    out = {}
    for name, eroded in (("paper", paper), ("physical", physical)):
        height = surface_profile(pos[section, 0], pos[section, up], ~eroded[section], edges, dx,
                                 -block_depth)
        depth = np.maximum(-height, 0.0)
        out[name] = {"height": height, "depth": depth,
                     **pit_metrics(centres, depth, threshold),
                     "eroded_particles": int(eroded.sum())}
        if particle_mass is not None:
            out[name]["eroded_mass_in_domain"] = float(eroded.sum() * particle_mass)
    top_view = None
    if snap.dim == 3:
        idx_x = np.clip(np.digitize(pos[:, 0], edges) - 1, 0, len(centres) - 1)
        idx_y = np.clip(np.digitize(pos[:, 1], edges) - 1, 0, len(centres) - 1)
        top = np.full((len(centres), len(centres)), -block_depth)
        keep = ~physical
        np.maximum.at(top, (idx_x[keep], idx_y[keep]), pos[keep, up] + 0.5 * dx)
        near_top = keep & (pos[:, up] + 0.5 * dx > top[idx_x, idx_y] - 1.5 * dx)
        surface_damage = np.zeros_like(top)
        np.maximum.at(surface_damage, (idx_x[near_top], idx_y[near_top]),
                      snap.damage[coat][near_top])
        top_view = (np.maximum(-top, 0.0), surface_damage)
    return out, centres, top_view
