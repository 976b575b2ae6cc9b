"""Cell-linked neighbour list against the O(N^2) brute force."""

import numpy as np
import pytest

from awjpipe.sph.neighbours import (CellGrid, bounds, max_displacement, neighbour_list,
                                    phase_count, phase_members)


def brute_force_pairs(x, radius):
    """All ordered pairs (i, j), i != j, closer than radius: the O(N^2) reference."""
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(axis=-1)
    i, j = np.nonzero(d2 < radius * radius)
    return {(a, b) for a, b in zip(i.tolist(), j.tolist()) if a != b}


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("layout", ["uniform", "clustered"])
def test_neighbour_list_equals_brute_force(dim, layout):
    rng = np.random.default_rng(7 + dim)
    n = 600 if dim == 2 else 900
    x = rng.random((n, dim))
    if layout == "clustered":  # a dense blob inside a sparse cloud, over-filling rows
        x[: n // 2] = 0.5 + 0.03 * rng.standard_normal((n // 2, dim))
    radius = 0.09 if dim == 2 else 0.15
    grid = CellGrid(x, radius)
    xs = x[grid.order]
    nbr, nnb = neighbour_list(xs, grid, radius, width=4)  # too narrow: must grow
    found = {(int(grid.order[i]), int(grid.order[j]))
             for i in range(n) for j in nbr[i, :nnb[i]]}
    assert found == brute_force_pairs(x, radius)
    assert nbr.shape[1] >= nnb.max()
    assert nbr.dtype == np.uint32   # the pair loops index without a negative-index test
    # the half list: each of those pairs once, at its lower (sorted) index
    nbr, nnb = neighbour_list(xs, grid, radius, width=4, half=True)
    listed = [(i, int(j)) for i in range(n) for j in nbr[i, :nnb[i]]]
    assert all(j > i for i, j in listed)
    assert len(listed) == len(found) // 2
    assert {(int(grid.order[i]), int(grid.order[j])) for i, j in listed} | {
        (int(grid.order[j]), int(grid.order[i])) for i, j in listed} == found


def test_cell_order_sorts_by_cell():
    rng = np.random.default_rng(3)
    x = rng.random((400, 2))
    grid = CellGrid(x, 0.1)
    cells = np.floor((x[grid.order] - x.min(axis=0)) / 0.1).astype(int)
    linear = cells[:, 0] + grid.dims[0] * cells[:, 1]
    assert np.all(np.diff(linear) >= 0)
    assert sorted(grid.order.tolist()) == list(range(400))


def test_bounds_and_displacement_equal_numpy():
    rng = np.random.default_rng(5)
    for dim in (2, 3):
        x = rng.standard_normal((300, dim))
        moved = x + 1e-3 * rng.standard_normal(x.shape)
        lo, hi = bounds(x)
        assert np.array_equal(lo, x.min(axis=0)) and np.array_equal(hi, x.max(axis=0))
        assert max_displacement(moved, x) == np.sqrt(((moved - x) ** 2).sum(axis=1)).max()
    lo, hi = bounds(np.zeros((0, 2)))
    assert np.array_equal(lo, [0.0, 0.0]) and np.array_equal(hi, [0.0, 0.0])


def test_phase_runs_cover_the_stripes_and_split_the_work():
    # six stripes of four rows; the odd ones (1, 3, 5) hold rows of 10, 1 and 1 pairs
    stripes = np.array([0, 4, 8, 12, 16, 20, 24])
    nnb = np.zeros(24, np.int32)
    nnb[4:8], nnb[12:16], nnb[20:24] = 10, 1, 1
    colours = np.arange(6) % 2
    members, starts = phase_members(stripes, colours, nnb, 1, 2)
    assert members.tolist() == [*range(4, 8), *range(12, 16), *range(20, 24)]
    assert members.dtype == np.uint64
    # a row's work is its pairs plus one: 44, 8 and 8. The heavy first stripe alone
    # (44 against 16) splits it better than a cut by particle counts, after stripe 3
    # (52 against 8)
    assert starts.tolist() == [0, 4, 12]
    members, starts = phase_members(stripes, colours, nnb, 0, 1)
    assert members.tolist() == [*range(0, 4), *range(8, 12), *range(16, 20)]
    assert starts.tolist() == [0, 12]


@pytest.mark.parametrize("dim, side, phases", [(2, 30, 2), (3, 14, 6)])
def test_rows_of_one_colour_never_reach_one_particle(dim, side, phases):
    """Each phase's stripes write disjoint sets of particles (a row i and its listed j),
    and every particle is in exactly one phase: what lets two threads share a phase."""
    rng = np.random.default_rng(3)
    x = rng.uniform(0.0, side * 0.1, (side**dim, dim))
    radius = 0.25
    grid = CellGrid(x, radius)
    x = x[grid.order]
    nbr, nnb = neighbour_list(x, grid, radius, 64, half=True)
    stripes, colours = grid.stripe_bounds()
    assert phase_count(colours) == phases
    seen = np.zeros(len(x), np.int64)
    for phase in range(phases):
        members, _ = phase_members(stripes, colours, nnb, phase, 1)
        seen[members.astype(np.int64)] += 1
        owner = np.full(len(x), -1)
        for k in np.nonzero(colours == phase)[0]:
            rows = range(stripes[k], stripes[k + 1])
            reached = {j for i in rows for j in [i, *nbr[i, :nnb[i]].tolist()]}
            reached = np.fromiter(reached, np.int64)
            assert np.all((owner[reached] == -1) | (owner[reached] == k)), (phase, k)
            owner[reached] = k
    assert np.all(seen == 1)
