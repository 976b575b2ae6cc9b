"""Total-Lagrangian SPH for solids (sph.solid = total_lagrangian).

A solid body keeps its reference configuration X (the positions where the solver
starts) and the pairs that lie within the kernel's support there: its bonds. With the
reference volumes V_j, the kernel gradient corrected in the reference configuration
(Bonet and Lok, CMAME 180, 1999),

    g_ij = M_i^-T grad W(X_i - X_j),   M_i = sum_j V_j (X_j - X_i) (x) grad W(X_i - X_j),

the deformation gradient and its rate are

    F_i = sum_j V_j (x_j - x_i) (x) g_ij,   dF_i/dt = sum_j V_j (v_j - v_i) (x) g_ij,

both exact for a linear field up to a free surface. At a free surface the neighbourhood
is one-sided, so a field with curvature (a bent plate's) comes out as if a distance of
order h inside it. With sph.tl_gradient = quadratic, g_ij is instead the gradient row of
the moving-least-squares fit of a quadratic (Belytschko et al., IJNME 37, 1994; Liu,
Jun and Zhang, IJNMF 20, 1995) weighted by V_j W_ij,

    g_ij = W_ij E A_i^-1 q(X_j - X_i) / h,   A_i = sum_j V_j W_ij q(X_j - X_i) q(X_j - X_i)^T,

q(d) = (d, the products d_a d_b) / h and E the rows of the linear terms, exact for a
quadratic field to the surface. A particle with too few bonds for the fit (a lattice
corner; QUADRATIC_BONDS_PER_TERM) or a near-singular A_i keeps the linear g_ij. The
force and energy below hold for any g_ij, so neither changes.

The constitutive models stay the updated-Lagrangian ones: they take the velocity
gradient L = dF/dt F^-1 (the Jaumann rate of the deviatoric stress, plasticity, damage)
and the density rho_0 / det F
(drho/dt = -rho tr L). The Cauchy stress sigma = s - p I becomes the first
Piola-Kirchhoff stress P = J sigma F^-T, and

    m_i dv_i/dt = sum_j V_i V_j (P_i g_ij - P_j g_ji),   de_i/dt = V_i / m_i P_i : dF_i/dt,

the energy equation being the exact counterpart of the force (Reveles, PhD thesis,
Cranfield 2007; Ganzenmueller, CMAME 286, 2015, sec. 2).

Zero-energy modes: F, fitted to a neighbourhood, cannot see a particle's motion that
no linear map explains. Ganzenmueller's control (CMAME 286, 2015, eq. 24) pulls each
bond towards what F predicts, with the error delta_ij = ((F_i + F_j) X_ij - 2 x_ij) .
x_ij / |x_ij| (X_ij = X_j - X_i, x_ij = x_j - x_i):

    f_i = -alpha / 2 sum_j V_i V_j W_ij E delta_ij / |X_ij|^2  x_ij / |x_ij|,

E the Young's modulus. Its work goes to the internal energy (booked as
hourglass_work), so energy stays exact. The artificial viscosity acts on the bonds
in the current configuration as between updated-Lagrangian solids (Monaghan 1992).

Failure: a bond breaks when the damage of either particle reaches 1, so a particle
that fails loses all its bonds and goes on as an updated-Lagrangian fragment, which
flows with the water and meets the body as any other solid does. The particles round
it correct their gradients over the bonds they keep; one whose bonds no longer span
M (det M below half a lattice corner's) becomes a fragment too, and so does a body too
small to span it. Breaking bonds, unlike re-referencing, keeps the body's undamaged part
total-Lagrangian however far the fragments flow.

Bodies: each connected set of bonds is one body. The updated-Lagrangian pair pass
skips the pairs within one body (their forces are these) and keeps the pairs between
bodies, so two bodies meet by the same contact as before, each with its own reference.
"""

import math

import numpy as np

from awjpipe.checks import ConfigError
from awjpipe.jit import njit, pjit, prange
from awjpipe.materials import params as P
from awjpipe.materials.elastic import young_modulus
from awjpipe.sph.artificial_viscosity import monaghan
from awjpipe.sph.kernels import norm, shape_f, shape_w
from awjpipe.sph.tensor import inverse3

# det M below which a particle's bonds do not span its neighbourhood, by dimension: half
# of what the corner of a square (cubic) lattice keeps at hdx = 1.3, 0.137 in 2D (0.021
# in 3D), so a corner stays on its body. A line of particles has det M = 0; a
# three-particle grain (2 spacings across) 0.018-0.041, and its M^-1 blew it apart at
# 360 m/s; the edge of a grain 4 spacings across keeps at least 0.096.
SPAN_FLOOR = (0.0, 0.0, 0.068, 0.0105)


def total_lagrangian_materials(numerics, materials):
    """Per material (solver order): whether it is a total-Lagrangian solid, i.e. a
    solid under sph.solid = total_lagrangian and not in sph.updated_materials."""
    names = [m.name for m in materials]
    unknown = sorted(set(numerics.updated_materials) - set(names))
    if unknown:
        raise ConfigError(f"sph.updated_materials: allowed names of the scene's materials "
                          f"{names}, got {unknown[0]!r}")
    return np.array([numerics.solid == "total_lagrangian" and m.row[P.STRENGTH] != P.STRENGTH_NONE
                     and m.name not in numerics.updated_materials for m in materials], np.bool_)


class ReferenceBodies:
    """The bonds of the solids, in reference indices r (the order of `ref_pid`), and what
    the step needs of them. `current[r]` is reference particle r's index in the solver's
    particle arrays (-1 once removed); `active[r]` is false for a fragment."""

    def __init__(self, pt, table, nbr, nnb, kid, h, bonded, gradient="linear"):
        dim = pt.dim
        solid = bonded[pt.mat]
        i_idx = np.repeat(np.arange(pt.n), nnb)
        j_idx = nbr[np.arange(nbr.shape[1])[None, :] < nnb[:, None]]
        r = np.linalg.norm(pt.x[i_idx] - pt.x[j_idx], axis=1)
        keep = (solid[i_idx] & solid[j_idx] & (pt.mat[i_idx] == pt.mat[j_idx])
                & (r < 2.0 * h))
        members = np.flatnonzero(solid)
        ref_of = np.full(pt.n, -1, np.int64)
        ref_of[members] = np.arange(members.size)
        a, b = ref_of[i_idx[keep]], ref_of[j_idx[keep]]
        both = np.concatenate([a, b])
        order = np.argsort(both, kind="stable")
        self.partner = np.ascontiguousarray(np.concatenate([b, a])[order])
        self.start = np.zeros(members.size + 1, np.int64)
        np.cumsum(np.bincount(both, minlength=members.size), out=self.start[1:])
        self.ref_pid = pt.pid[members].copy()
        self.X = np.ascontiguousarray(pt.x[members])
        self.volume = pt.mass[members] / pt.rho[members]
        self.mat = pt.mat[members].copy()
        self.kid, self.h, self.dim = int(kid), float(h), dim
        self.quadratic_gradient = gradient == "quadratic"
        nb = self.partner.size
        self.intact = np.ones(nb, np.bool_)
        self.w0 = np.zeros(nb)
        self.g_own = np.zeros((nb, 3))      # g_ij, seen from the row's particle i
        self.g_partner = np.zeros((nb, 3))  # g_ji, seen from the partner j
        self.active = np.ones(members.size, np.bool_)
        self.current = members.astype(np.int64)
        self.F = np.broadcast_to(np.eye(3), (members.size, 3, 3)).copy()
        self.Fdot = np.zeros((members.size, 3, 3))
        self.Finv = np.zeros((members.size, 3, 3))
        self.PK = np.zeros((members.size, 3, 3))
        self.quadratic = np.zeros(members.size, np.bool_)   # where g is the quadratic fit's
        self._correct()
        self.body = _bodies(self.start, self.partner, self.intact, self.active)

    @property
    def n_active(self):
        return int(self.active.sum())

    def _correct(self):
        """g over the intact bonds; a particle whose bonds do not span M turns fragment,
        and its bonds break, until none changes."""
        while True:
            spans = _corrections(self.X, self.volume, self.start, self.partner, self.intact,
                                 self.active, self.kid, self.h, self.dim, self.w0, self.g_own,
                                 self.g_partner)
            lost = self.active & ~spans
            if not lost.any():
                if self.quadratic_gradient:
                    self.quadratic = _quadratic_gradients(
                        self.X, self.volume, self.start, self.partner, self.intact, spans,
                        self.kid, self.h, self.dim, self.g_own, self.g_partner)
                return
            self.active &= spans
            _break_bonds_of(self.start, self.partner, self.active, self.intact)

    def locate(self, pid):
        """Map the reference particles to the solver's current order (after it permuted,
        added or removed particles); those removed turn fragment."""
        where = np.full(max(int(pid.max()), int(self.ref_pid.max())) + 1, -1, np.int64)
        where[pid] = np.arange(pid.size)
        self.current = where[self.ref_pid]
        gone = self.active & (self.current < 0)
        if gone.any():
            self.fail(gone)

    def fail(self, failed):
        """Turn the reference particles where `failed` into fragments: their bonds break,
        and the bodies are found again."""
        self.active &= ~failed
        _break_bonds_of(self.start, self.partner, self.active, self.intact)
        self._correct()
        self.body = _bodies(self.start, self.partner, self.intact, self.active)

    def break_failed(self, damage):
        """After a committed step: every active particle with damage >= 1 [-], or whose
        deformation gradient turned inside out, fails. True where something broke."""
        failed = _failed(self.current, self.active, damage, self.F)
        if not failed.any():
            return False
        self.fail(failed)
        return True

    def body_of(self, n):
        """The body id of each of the solver's n particles, -1 off any body."""
        body = np.full(n, -1, np.int64)
        on = self.active & (self.current >= 0)
        body[self.current[on]] = self.body[on]
        return body


@njit
def _corrections(X, volume, start, partner, intact, active, kid, h, dim, w0, g_own, g_partner):
    """Reference kernel values and corrected gradients of every intact bond; True where a
    particle's bonds span M."""
    n = X.shape[0]
    inv_h = 1.0 / h
    w_norm = norm(kid, h, dim)
    f_norm = w_norm * inv_h * inv_h
    minv = np.zeros((n, 3, 3))
    spans = np.zeros(n, np.bool_)
    grad = np.zeros(3)
    M = np.zeros((3, 3))
    for r in range(n):
        if not active[r]:
            continue
        M[:] = 0.0
        count = 0
        for b in range(start[r], start[r + 1]):
            if not intact[b]:
                continue
            j = partner[b]
            dist2 = 0.0
            for d in range(dim):
                dist2 += (X[r, d] - X[j, d]) ** 2
            f = f_norm * shape_f(kid, math.sqrt(dist2) * inv_h)
            for a in range(dim):
                for c in range(dim):
                    M[a, c] += volume[j] * (X[j, a] - X[r, a]) * f * (X[r, c] - X[j, c])
            count += 1
        if dim == 2:
            M[2, 2] = 1.0
        if count >= dim and inverse3(M, minv[r]) >= SPAN_FLOOR[dim]:
            spans[r] = True
    for r in range(n):
        for b in range(start[r], start[r + 1]):
            j = partner[b]
            if not (intact[b] and spans[r] and spans[j]):
                continue
            dist2 = 0.0
            for d in range(dim):
                dist2 += (X[r, d] - X[j, d]) ** 2
            q = math.sqrt(dist2) * inv_h
            w0[b] = w_norm * shape_w(kid, q)
            f = f_norm * shape_f(kid, q)
            for d in range(3):
                grad[d] = f * (X[r, d] - X[j, d]) if d < dim else 0.0
            for a in range(3):
                own = 0.0
                other = 0.0
                for c in range(3):   # M^-T grad: column a of M^-1
                    own += minv[r, c, a] * grad[c]
                    other -= minv[j, c, a] * grad[c]
                g_own[b, a] = own
                g_partner[b, a] = other
    return spans


# |pivot| / max |diagonal| of A_i below which a particle keeps the linear gradient (a
# degenerate set of bonds); and the bonds a fit needs per term of q. A face of the 2D
# lattice has 12 bonds for the 5 terms and is fitted; with 7 (a lattice corner) the
# oscillating plate's tip blew up within 200 steps, and with 10 a rim particle of the
# colliding rings within 400
QUADRATIC_PIVOT_FLOOR = 1e-6
QUADRATIC_BONDS_PER_TERM = 2.4


@njit
def _basis(d, h, dim, q):
    """q(d): the dim linear terms, then the dim (dim + 1) / 2 products, over h."""
    for a in range(dim):
        q[a] = d[a] / h
    k = dim
    for a in range(dim):
        for b in range(a, dim):
            q[k] = d[a] * d[b] / (h * h)
            k += 1


@njit
def _linear_rows(A, dim, out):
    """out = the first dim rows of A^-1 (A symmetric, by Gauss-Jordan with partial
    pivoting; A is overwritten); the smallest |pivot| / max |diagonal|."""
    n = A.shape[0]
    scale = 0.0
    for a in range(n):
        scale = max(scale, abs(A[a, a]))
    rhs = np.zeros((n, dim))
    for a in range(dim):
        rhs[a, a] = 1.0
    smallest = np.inf
    for c in range(n):
        pivot = c
        for r in range(c + 1, n):
            if abs(A[r, c]) > abs(A[pivot, c]):
                pivot = r
        if pivot != c:
            for k in range(n):
                A[c, k], A[pivot, k] = A[pivot, k], A[c, k]
            for k in range(dim):
                rhs[c, k], rhs[pivot, k] = rhs[pivot, k], rhs[c, k]
        smallest = min(smallest, abs(A[c, c]) / scale)
        if A[c, c] == 0.0:
            return 0.0
        inv = 1.0 / A[c, c]
        for k in range(n):
            A[c, k] *= inv
        for k in range(dim):
            rhs[c, k] *= inv
        for r in range(n):
            if r != c and A[r, c] != 0.0:
                m = A[r, c]
                for k in range(n):
                    A[r, k] -= m * A[c, k]
                for k in range(dim):
                    rhs[r, k] -= m * rhs[c, k]
    for a in range(dim):   # A^-1 is symmetric: its first rows are rhs's columns
        for k in range(n):
            out[a, k] = rhs[k, a]
    return smallest


@njit
def _quadratic_gradients(X, volume, start, partner, intact, spans, kid, h, dim, g_own,
                         g_partner):
    """Overwrite g_ij with the quadratic fit's where A_i is well conditioned (a row's
    weights are all one particle's, so its F stays one fit); True where it is."""
    n = X.shape[0]
    nq = dim + dim * (dim + 1) // 2
    rows = np.zeros((n, dim, nq))
    good = np.zeros(n, np.bool_)
    A = np.zeros((nq, nq))
    q = np.zeros(nq)
    d = np.zeros(dim)
    for r in range(n):
        if not spans[r]:
            continue
        A[:] = 0.0
        count = 0
        for b in range(start[r], start[r + 1]):
            if not intact[b]:
                continue
            j = partner[b]
            dist2 = 0.0
            for a in range(dim):
                d[a] = X[j, a] - X[r, a]
                dist2 += d[a] ** 2
            w = volume[j] * shape_w(kid, math.sqrt(dist2) / h)
            _basis(d, h, dim, q)
            for a in range(nq):
                for c in range(nq):
                    A[a, c] += w * q[a] * q[c]
            count += 1
        if count >= QUADRATIC_BONDS_PER_TERM * nq:
            good[r] = _linear_rows(A, dim, rows[r]) >= QUADRATIC_PIVOT_FLOOR
    for r in range(n):
        for b in range(start[r], start[r + 1]):
            j = partner[b]
            if not intact[b]:
                continue
            dist2 = 0.0
            for a in range(dim):
                d[a] = X[j, a] - X[r, a]
                dist2 += d[a] ** 2
            w = shape_w(kid, math.sqrt(dist2) / h)
            if good[r]:
                _fitted_gradient(rows[r], d, h, dim, w, q, g_own[b])
            if good[j]:
                for a in range(dim):
                    d[a] = -d[a]
                _fitted_gradient(rows[j], d, h, dim, w, q, g_partner[b])
    return good


@njit
def _fitted_gradient(rows, d, h, dim, w, q, out):
    """out = W E A^-1 q(d) / h: the gradient weight of a fitted particle's bond along d
    (rows = E A^-1, w = W of the bond, q scratch)."""
    _basis(d, h, dim, q)
    for a in range(dim):
        g = 0.0
        for k in range(q.size):
            g += rows[a, k] * q[k]
        out[a] = w * g / h


@njit
def _break_bonds_of(start, partner, active, intact):
    for r in range(start.size - 1):
        for b in range(start[r], start[r + 1]):
            if not (active[r] and active[partner[b]]):
                intact[b] = False


@njit
def _failed(current, active, damage, F):
    """Active particles at damage 1, or whose F turned inside out (det F <= 0)."""
    failed = np.zeros(current.size, np.bool_)
    out = np.zeros((3, 3))
    for r in range(current.size):
        if active[r] and current[r] >= 0:
            failed[r] = damage[current[r]] >= 1.0 or inverse3(F[r], out) <= 0.0
    return failed


@njit
def _bodies(start, partner, intact, active):
    """Connected components of the intact bonds (union-find); -1 for a fragment."""
    n = start.size - 1
    root = np.arange(n)
    for r in range(n):
        for b in range(start[r], start[r + 1]):
            if not intact[b]:
                continue
            a, c = r, partner[b]
            while root[a] != a:
                a = root[a]
            while root[c] != c:
                c = root[c]
            if a != c:
                root[max(a, c)] = min(a, c)
    body = np.full(n, -1, np.int64)
    for r in range(n):
        if active[r]:
            a = r
            while root[a] != a:
                a = root[a]
            body[r] = a
    return body


def total_lagrangian_rates(ref, state, table, opt, hourglass_alpha, L, rates, de_hourglass):
    """Add the bodies' stress, viscosity and hourglass forces and work to `rates` (a
    fields.Rates the updated-Lagrangian pair pass has filled), set L of every body
    particle and add -rho tr L to its density rate."""
    de_hourglass[:] = 0.0   # a fragment's too: it has left the bonds
    _deformation(ref.current, ref.active, ref.start, ref.partner, ref.intact, ref.volume,
                 ref.g_own, state.x, state.v, state.p, state.s, ref.F, ref.Fdot, ref.Finv,
                 ref.PK, L, rates.drho, state.rho, ref.dim)
    _forces(ref.current, ref.active, ref.start, ref.partner, ref.intact, ref.volume, ref.X,
            ref.g_own, ref.g_partner, ref.w0, ref.mat, table, ref.F, ref.Fdot, ref.PK,
            state.x, state.v, state.mass, state.rho, state.c, opt.kid, opt.h, opt.av_alpha,
            opt.av_beta, float(hourglass_alpha), rates.acc, rates.de, rates.de_visc,
            de_hourglass, ref.dim)


@pjit
def _deformation(current, active, start, partner, intact, volume, g_own, x, v, p, s,
                 F, Fdot, Finv, PK, L, drho, rho, dim):
    """F, dF/dt, F^-1 and P of every body particle, its L, and -rho tr L to its drho."""
    for r in prange(current.size):
        i = current[r]
        if not active[r] or i < 0:
            continue
        for a in range(3):   # sums into the particle's own rows: nothing to allocate
            for c in range(3):
                F[r, a, c] = 0.0
                Fdot[r, a, c] = 0.0
                Finv[r, a, c] = 0.0
        for b in range(start[r], start[r + 1]):
            if not intact[b]:
                continue
            j = current[partner[b]]
            vj = volume[partner[b]]
            for a in range(dim):
                dxa = x[j, a] - x[i, a]
                dva = v[j, a] - v[i, a]
                for c in range(dim):
                    F[r, a, c] += vj * dxa * g_own[b, c]
                    Fdot[r, a, c] += vj * dva * g_own[b, c]
        if dim == 2:
            F[r, 2, 2] = 1.0
        J = inverse3(F[r], Finv[r])
        trace = 0.0
        for a in range(3):
            for c in range(3):
                lg = 0.0   # L = dF/dt F^-1
                pk = 0.0   # P = J sigma F^-T, sigma = s - p I
                for k in range(3):
                    lg += Fdot[r, a, k] * Finv[r, k, c]
                    pk += (s[i, a, k] - (p[i] if a == k else 0.0)) * Finv[r, c, k]
                PK[r, a, c] = J * pk
                L[i, a, c] = lg
            trace += L[i, a, a]
        drho[i] -= rho[i] * trace   # to the other bodies' approach (equations.py)


@pjit
def _forces(current, active, start, partner, intact, volume, X, g_own, g_partner, w0, mat,
            table, F, Fdot, PK, x, v, mass, rho, c, kid, h, av_alpha, av_beta, alpha,
            acc, de, de_visc, de_hourglass, dim):
    inv_h = 1.0 / h
    f_norm = norm(kid, h, dim) * inv_h * inv_h
    eta2 = 0.01 * h * h
    for r in prange(current.size):
        i = current[r]
        if not active[r] or i < 0:
            continue
        vi = volume[r]
        inv_m = 1.0 / mass[i]
        power = 0.0
        for a in range(3):
            for b in range(3):
                power += PK[r, a, b] * Fdot[r, a, b]
        dei = vi * inv_m * power
        visc_heat = 0.0
        hg_work = 0.0
        stiffness = 0.5 * alpha * young_modulus(table[mat[r]])
        for b in range(start[r], start[r + 1]):
            if not intact[b]:
                continue
            q_ref = partner[b]
            j = current[q_ref]
            vj = volume[q_ref]
            # stress: V_i V_j (P_i g_ij - P_j g_ji)
            for a in range(dim):
                fa = 0.0
                for k in range(dim):
                    fa += PK[r, a, k] * g_own[b, k] - PK[q_ref, a, k] * g_partner[b, k]
                acc[i, a] += vi * vj * fa * inv_m
            # the viscosity, on the current pair (x_i - x_j as the updated pass takes it)
            r2 = 0.0
            vr = 0.0
            for a in range(dim):
                dxa = x[i, a] - x[j, a]
                r2 += dxa * dxa
                vr += (v[i, a] - v[j, a]) * dxa
            kf = f_norm * shape_f(kid, math.sqrt(r2) * inv_h)
            if kf != 0.0 and (av_alpha > 0.0 or av_beta > 0.0):
                visc = monaghan(vr, r2, eta2, h, c[i], c[j], rho[i], rho[j], av_alpha, av_beta)
                for a in range(dim):
                    acc[i, a] -= mass[j] * kf * visc * (x[i, a] - x[j, a])
                visc_heat += 0.5 * mass[j] * kf * visc * vr
            # the hourglass control: the bond's error against both F's prediction
            if alpha > 0.0:
                ref2 = 0.0
                for a in range(dim):
                    ref2 += (X[q_ref, a] - X[r, a]) ** 2
                rr = math.sqrt(r2)
                delta = 0.0
                for a in range(dim):
                    pred = 0.0
                    for k in range(dim):
                        pred += (F[r, a, k] + F[q_ref, a, k]) * (X[q_ref, k] - X[r, k])
                    delta += (pred - 2.0 * (x[j, a] - x[i, a])) * (x[j, a] - x[i, a])
                delta /= rr
                coef = -stiffness * vi * vj * w0[b] * delta / (ref2 * rr)
                work = 0.0
                for a in range(dim):
                    fa = coef * (x[j, a] - x[i, a])
                    acc[i, a] += fa * inv_m
                    work -= 0.5 * fa * (v[i, a] - v[j, a])
                hg_work += work * inv_m
        de[i] += dei + visc_heat + hg_work
        de_visc[i] += visc_heat
        de_hourglass[i] = hg_work
