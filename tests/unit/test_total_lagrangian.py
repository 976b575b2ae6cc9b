"""sph/total_lagrangian.py: the reference bonds and their corrected gradients, F and L
of a linear motion, the hourglass control, bond breaking, bodies, and the solver's
closed-system books under sph.solid = total_lagrangian."""

import numpy as np
import pytest

from awjpipe.checks import ConfigError
from awjpipe.materials.elastic import young_modulus
from awjpipe.scenes.parts.geometry import lattice
from awjpipe.sph.numerics import Numerics, numerics_from_config
from awjpipe.sph.particles import Particles
from awjpipe.sph.solver import Solver
from awjpipe.sph.total_lagrangian import QUADRATIC_BONDS_PER_TERM

DX = 1.0e-5
TL = dict(solid="total_lagrangian", threads=1)


def block(material, dim=2, n=8, name="zro2"):
    mat = material(name)
    x = lattice([0.0] * dim, [n * DX] * dim, DX)
    return Particles.create(x, np.zeros_like(x), mat.density * DX**dim, mat.density, 0), [mat]


@pytest.mark.parametrize("dim", [2, 3])
def test_f_and_l_of_a_linear_motion_are_exact_to_the_free_surface(material, dim):
    """x = A X + b with v = B X: every particle, corners included, gets F = A and
    L = B A^-1, and the density rate -rho tr L."""
    pt, mats = block(material, dim, n=6)
    solver = Solver(pt, mats, DX, Numerics(**TL))
    rng = np.random.default_rng(3)
    A = np.eye(dim) + 0.01 * rng.normal(size=(dim, dim))
    B = 1e3 * rng.normal(size=(dim, dim))
    p, ref = solver.particles, solver.reference
    p.x[ref.current] = ref.X @ A.T + 1e-6
    p.v[ref.current] = ref.X @ B.T
    solver.rates()
    assert ref.n_active == p.n
    F = ref.F[:, :dim, :dim]
    assert np.abs(F - A).max() < 1e-10
    L_expected = B @ np.linalg.inv(A)
    L = solver.L[:, :dim, :dim]
    assert np.abs(L - L_expected).max() < 1e-9 * np.abs(L_expected).max()
    assert solver.drho == pytest.approx(-p.rho * np.trace(L_expected), rel=1e-9)
    # a linear motion leaves the hourglass control nothing but round-off: against the
    # power of a unit strain at this rate, E / rho |B| [J/kg/s]
    unit_power = young_modulus(mats[0].row) / mats[0].density * np.abs(B).max()
    assert np.abs(solver.de_hourglass).max() < 1e-12 * unit_power


@pytest.mark.parametrize("dim", [2, 3])
def test_the_quadratic_gradient_gets_f_of_a_bent_block_exact_to_its_surface(material, dim):
    """x = X + u(X), u quadratic (as in bending): with sph.tl_gradient = quadratic every
    particle with enough bonds for the fit gets F = I + grad u, on the block's faces
    too; the linear gradient misses it there, where the neighbourhood is one-sided."""
    rng = np.random.default_rng(5)
    C = 1e-2 / (6 * DX) * rng.normal(size=(dim, dim, dim))   # u_a = C_abc X_b X_c

    def f_error(gradient):
        pt, mats = block(material, dim, n=6)
        solver = Solver(pt, mats, DX, Numerics(**TL, tl_gradient=gradient))
        p, ref = solver.particles, solver.reference
        p.x[ref.current] = ref.X + np.einsum("abc,nb,nc->na", C, ref.X, ref.X)
        solver.rates()
        expected = np.eye(dim) + np.einsum("abc,nc->nab", C + C.transpose(0, 2, 1), ref.X)
        error = np.abs(ref.F[:, :dim, :dim] - expected).max(axis=(1, 2))
        return error, ref.quadratic, np.diff(ref.start), ref.X

    quadratic, fitted, bonds, X = f_error("quadratic")
    linear, *_ = f_error("linear")
    # the fit is made where there are enough bonds for its terms, on a face too
    terms = dim + dim * (dim + 1) // 2
    assert (fitted == (bonds >= QUADRATIC_BONDS_PER_TERM * terms)).all()
    on_face = (X.min(axis=1) < DX) | (X.max(axis=1) > 5 * DX)
    assert (fitted & on_face).any()
    strain = np.abs(C).max() * 6 * DX
    assert quadratic[fitted].max() < 1e-9 * strain
    assert linear[fitted].max() > 0.1 * strain


def test_hourglass_control_pulls_a_particle_back_to_what_f_predicts(material):
    """One interior particle moved off the affine field: the control's force on it
    points back, and is zero with alpha = 0."""
    forces = []
    for alpha in (0.0, 5.0):
        pt, mats = block(material, n=8)
        solver = Solver(pt, mats, DX, Numerics(**TL, tl_hourglass=alpha, av_alpha=0.0,
                                               av_beta=0.0))
        p = solver.particles
        centre = int(np.argmin(np.linalg.norm(p.x - 4 * DX, axis=1)))
        p.x[centre, 0] += 0.02 * DX
        solver.rates()
        forces.append(solver.acc[centre, 0] * p.mass[centre])
    assert forces[1] < min(forces[0], 0.0)


def test_a_particle_at_damage_one_breaks_its_bonds_and_goes_on_updated(material):
    pt, mats = block(material, n=8)
    solver = Solver(pt, mats, DX, Numerics(**TL))
    ref = solver.reference
    assert np.unique(solver.body).size == 1 and ref.n_active == pt.n
    p = solver.particles
    centre = int(np.argmin(np.linalg.norm(p.x - 4 * DX, axis=1)))
    p.damage[centre] = 1.0
    assert ref.break_failed(p.damage)
    r = int(np.flatnonzero(ref.current == centre)[0])
    assert not ref.active[r] and solver.reference.body_of(p.n)[centre] == -1
    bonds = slice(ref.start[r], ref.start[r + 1])
    assert not ref.intact[bonds].any()
    # its former partners keep spanning M over the bonds they have left
    partners = ref.partner[bonds]
    assert ref.active[partners].all()
    assert not ref.break_failed(p.damage)   # nothing new fails


def test_two_blocks_are_two_bodies_and_a_lone_particle_none(material):
    zro2 = material("zro2")
    a = lattice([0.0, 0.0], [4 * DX, 4 * DX], DX)
    b = a + [6 * DX, 0.0]
    lone = np.array([[20 * DX, 20 * DX]])
    x = np.concatenate([a, b, lone])
    pt = Particles.create(x, np.zeros_like(x), zro2.density * DX**2, zro2.density, 0)
    solver = Solver(pt, [zro2], DX, Numerics(**TL))
    body = solver.body[np.argsort(solver.particles.pid)]
    assert body[-1] == -1
    assert np.unique(body[:16]).size == 1 and np.unique(body[16:32]).size == 1
    assert body[0] != body[16]


def test_a_grain_too_small_to_span_m_stays_updated_and_a_lattice_corner_stays_bonded(material):
    """Three particles in an L (a grain 2 spacings across) span M too thinly to hold a
    reference (det M 0.018-0.041 against the floor of 0.068): all turn fragment. A 2 x 2
    block (0.078) and every particle of an 8 x 8 block, corners included (0.137), stay."""
    zro2 = material("zro2")
    ell = np.array([[0.0, 0.0], [DX, 0.0], [0.0, DX]]) + [40 * DX, 0.0]
    square = lattice([0.0, 0.0], [2 * DX, 2 * DX], DX) + [20 * DX, 0.0]
    plate = lattice([0.0, 0.0], [8 * DX, 8 * DX], DX)
    x = np.concatenate([plate, square, ell])
    pt = Particles.create(x, np.zeros_like(x), zro2.density * DX**2, zro2.density, 0)
    solver = Solver(pt, [zro2], DX, Numerics(**TL))
    body = solver.body[np.argsort(solver.particles.pid)]
    assert (body[-3:] == -1).all()
    assert (body[:64] == body[0]).all() and body[0] >= 0
    assert (body[64:68] == body[64]).all() and body[64] not in (-1, body[0])


def test_a_material_named_in_updated_materials_stays_updated(material):
    """sph.updated_materials: a total-Lagrangian coating under an updated grain."""
    zro2, grain = material("zro2"), material("abrasive")
    a = lattice([0.0, 0.0], [4 * DX, 4 * DX], DX)
    x = np.concatenate([a, a + [6 * DX, 0.0]])
    mat = np.repeat([0, 1], len(a))
    pt = Particles.create(x, np.zeros_like(x), zro2.density * DX**2, zro2.density, mat)
    solver = Solver(pt, [zro2, grain], DX, Numerics(**TL, updated_materials=["abrasive"]))
    body = solver.body[np.argsort(solver.particles.pid)]
    assert (body[:16] == body[0]).all() and body[0] >= 0
    assert (body[16:] == -1).all()
    with pytest.raises(ConfigError, match=r"^sph\.updated_materials: allowed names of the "
                                          r"scene's materials \['zro2', 'abrasive'\], got 'water'$"):
        Solver(pt, [zro2, grain], DX, Numerics(**TL, updated_materials=["water"]))


def test_a_wrong_formulation_is_refused_in_one_line():
    with pytest.raises(ConfigError, match=r"sph.solid: .*total_lagrangian"):
        numerics_from_config({"solid": "lagrangian"})
    with pytest.raises(ConfigError, match=r"sph.tl_hourglass"):
        numerics_from_config({"tl_hourglass": -1.0})
    with pytest.raises(ConfigError, match=r"^sph\.updated_materials: allowed a list of material "
                                          r"names, got 'abrasive'$"):
        numerics_from_config({"updated_materials": "abrasive"})


def test_contact_penalty_is_a_spring_within_a_spacing(material):
    """sph/contact_penalty.py: k (d - r) / r inside the spacing d with k = E* (2D: per unit
    depth; 3D: times d), nothing beyond it."""
    from awjpipe.sph.contact_penalty import penalty_force
    zro2 = material("zro2")
    table = np.ascontiguousarray(zro2.row[None, :])
    e_star = 0.5 * young_modulus(zro2.row)
    r = 0.8 * DX
    assert penalty_force(table, 0, 0, r * r, DX, 2) == pytest.approx(e_star * 0.2 * DX / r)
    assert penalty_force(table, 0, 0, r * r, DX, 3) == pytest.approx(e_star * DX * 0.2 * DX / r)
    assert penalty_force(table, 0, 0, (1.01 * DX) ** 2, DX, 2) == 0.0


def test_two_bodies_pressed_together_push_apart(material):
    """Two blocks one spacing apart, closing at 20 m/s: the contact stops and reverses them
    without the particles meeting, and each stays one body."""
    zro2 = material("zro2")
    a = lattice([0.0, 0.0], [6 * DX, 6 * DX], DX)
    b = a + [6 * DX, 0.0]
    x = np.concatenate([a, b])
    v = np.zeros_like(x)
    v[:36, 0], v[36:, 0] = 20.0, -20.0
    pt = Particles.create(x, v, zro2.density * DX**2, zro2.density, 0)
    solver = Solver(pt, [zro2], DX, Numerics(**TL))
    for _ in range(400):
        solver.step()
        p = solver.particles
        if p.v[p.pid < 36, 0].mean() < 0.0:
            break
    p = solver.particles
    assert p.v[p.pid < 36, 0].mean() < 0.0 < p.v[p.pid >= 36, 0].mean()
    assert solver.min_pair_distance > 0.5 * DX
    body = solver.body
    assert np.unique(body[p.pid < 36]).size == 1 and np.unique(body[p.pid >= 36]).size == 1


def test_a_scene_without_solids_runs_without_bodies(material):
    pt, mats = block(material, n=4, name="water")
    solver = Solver(pt, mats, DX, Numerics(**TL))
    assert solver.reference is None and (solver.body == -1).all()
    solver.step()
