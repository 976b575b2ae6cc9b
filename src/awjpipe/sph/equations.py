"""SPH rates of change: the pair loops and the per-particle passes between them.

Continuity, in the form that stays accurate across density ratios (each particle
uses its own density; e.g. Monaghan 2005, Colagrossi & Landrini 2003):
  drho_i/dt = rho_i sum_j V_j (v_i - v_j) . grad_i W_ij,  V_j = m_j / rho_j
over all neighbours. A fluid sliding over a solid then puts its tangential velocity
jump, which is not the solid's strain, into the solid's density rate (the `slip` scene);
sph.gradient_correction takes a solid's continuity from its own material instead (as
-tr L, where its own particles span M_i below; a lone particle, e.g. a one-particle
grain, keeps the form above), plus the corrected form of the above over the neighbours
of other solid bodies: their approach is the contact's compression, which neither
body's own L sees.
delta-SPH density diffusion within one fluid (Molteni & Colagrossi 2009):
  + delta h c0 sum_j V_j psi_ij . grad_i W_ij,  psi_ij = 2 (rho_j - rho_i) x_ji / r^2
Velocity gradient of solids, from neighbours of the same material only (a fluid
sliding past does not shear the solid's surface, and a grain of another solid is a
separate body: with L over all solids the coating's strain rate saw an alumina grain
2h away, before it struck, and that alone fractured ZrO2 under elastic grains):
  L_i = sum_j V_j (v_j - v_i) (x) B_i grad_i W_ij
Two solids of different materials meet by contact: pressure, both deviatoric stresses
and the viscosity (with sph.gradient_correction, through the corrected gradient below).
Momentum with the full Cauchy stress sigma = -p I + s, Monaghan (1992) viscosity
Pi_ij and the Gray-Monaghan-Swift (2001) artificial stress R:
  dv_i/dt = sum_j m_j [(sigma_i B_i + sigma_j B_j)/(rho_i rho_j) - Pi_ij I
                       + (R_i + R_j) f_ij^n] . grad_i W_ij,  f_ij = W(r)/W(dx)
B = I is standard SPH. With sph.gradient_correction, B_i = M_i^-1,
M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij over its solid neighbours (Randles &
Libersky 1996; Bonet & Lok 1999), in L, in the stress forces within a solid and in the solids'
continuity (as -rho tr L): L is then exact for a linear velocity field up to a free
surface, and, as the forces are the same corrected operator, the work they do is
exactly the stress power sum_i V_i sigma_i : L_i (energy stays closed). M_i spans the
solids of every body, and the contact's forces and compression use B_i too, so two
bodies pressed together at one stress are in equilibrium as one body is; only L, the
strain rate, stays each body's own. (With M_i over its own material and the contact
uncorrected, the `spall` scene's impact stress crossed the contact 30 % low.)
sph.hourglass = zeta damps, between solid particles, the relative velocity that the
mean gradient does not explain (the zero-energy modes the collocated gradient cannot
see), as a Morris-type viscosity nu = zeta c h on the residual; the idea of penalising
the departure from the linear field follows Ganzenmueller (2015, CMAME 286):
  dv_i/dt += sum_j 2 m_j zeta c_ij h / rho_ij (r^2/(r^2 + eta^2)) e_ij F_ij,
  e_ij = v_i - v_j - (L_i + L_j) x_ij / 2,   grad_i W_ij = F_ij x_ij
It is zero for a linear velocity field; what it dissipates is booked with the viscosity.
sph.interface_viscosity picks Pi_ij between a fluid and a solid particle. `pair` is
Monaghan's form above; across an interface that slips it acts as a friction, which an
inviscid fluid does not exert (water sliding at 300 m/s over ZrO2 sends a shear wave of
about 230 MPa into it, the `slip` scene). `normal` keeps only the approach along the
interface normal n, the direction of c_i + c_j with c = sum_k V_k grad W over neighbours
k of the solid's material (its colour gradient at both particles, the same for the pair,
so momentum stays exact): v_ij . x_ij -> (v_ij . n)(x_ij . n), pushing along n only. It
falls back to `pair` where |c_i + c_j| h < 0.05 (no surface there), where the solid's
own particles fill less than MIN_FILL of its support (a body a few particles across, whose
normal means little: a 2 x 2 elastic grain let water through it with `normal` there), and
where the fluid particle lies less than MIN_HEIGHT h above the solid one along n (it has
sunk into the surface layer: sliding past a surface particle between its neighbours, it
closed on it undamped to 0.097 spacings in a 60 deg AWJ run).
`none` leaves the pressure alone to keep the two apart.
Energy, the exact counterpart of that momentum equation (total energy is conserved
pair by pair):  de_i/dt = -1/2 sum_j m_j v_ij . T_ij . grad_i W_ij
The viscous share 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij and the artificial-stress
share are booked separately, so an energy budget can name what each one did.
"""

import math

import numpy as np

from awjpipe.jit import njit, pjit, prange
from awjpipe.materials import params as P
from awjpipe.materials.elastic import equivalent_strain_rate, stress_rate
from awjpipe.sph.kernels import SUPPORT, norm, shape_f, shape_w

# sph.interface_viscosity: the artificial viscosity of a fluid-solid pair
INTERFACE_PAIR, INTERFACE_NORMAL, INTERFACE_NONE = 0, 1, 2
MIN_FILL = 0.35   # `normal` needs a solid whose own particles fill this much of its support
MIN_HEIGHT = 0.4  # h; ... and a fluid particle this far above the solid one along n
INTERFACE_VISCOSITY = {"pair": INTERFACE_PAIR, "normal": INTERFACE_NORMAL,
                       "none": INTERFACE_NONE}


@pjit
def deviatoric_rates(table, mat, s, L, ds, eps_rate):
    """Jaumann stress rate and equivalent strain rate for solids; zero for fluids."""
    for i in prange(s.shape[0]):
        prm = table[mat[i]]
        if prm[P.STRENGTH] == P.STRENGTH_NONE:
            for a in range(3):
                for b in range(3):
                    ds[i, a, b] = 0.0
            eps_rate[i] = 0.0
            continue
        stress_rate(s[i], L[i], prm[P.SHEAR], ds[i])
        eps_rate[i] = equivalent_strain_rate(L[i])


@njit
def _principal_2d(sxx, syy, sxy):
    """Principal values and rotation (cos, sin) of a symmetric 2x2 tensor."""
    theta = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
    cs, sn = math.cos(theta), math.sin(theta)
    s1 = cs * cs * sxx + 2.0 * cs * sn * sxy + sn * sn * syy
    s2 = sn * sn * sxx - 2.0 * cs * sn * sxy + cs * cs * syy
    return s1, s2, cs, sn


@njit
def symmetric_eigen3(a, vec):
    """Cyclic Jacobi: diagonalise the symmetric 3x3 `a` in place (eigenvalues on its
    diagonal) and write the eigenvectors as the columns of `vec`. No allocation, so
    it is safe and fast inside prange."""
    for r in range(3):
        for k in range(3):
            vec[r, k] = 1.0 if r == k else 0.0
    for _ in range(32):
        off = a[0, 1] ** 2 + a[0, 2] ** 2 + a[1, 2] ** 2
        if off <= 1e-30 * (a[0, 0] ** 2 + a[1, 1] ** 2 + a[2, 2] ** 2) or off == 0.0:
            return
        for pp, qq in ((0, 1), (0, 2), (1, 2)):
            apq = a[pp, qq]
            if apq == 0.0:
                continue
            theta = (a[qq, qq] - a[pp, pp]) / (2.0 * apq)
            t = (1.0 if theta >= 0.0 else -1.0) / (abs(theta) + math.sqrt(theta * theta + 1.0))
            cs = 1.0 / math.sqrt(t * t + 1.0)
            sn = t * cs
            for k in range(3):
                akp, akq = a[k, pp], a[k, qq]
                a[k, pp] = cs * akp - sn * akq
                a[k, qq] = sn * akp + cs * akq
            for k in range(3):
                apk, aqk = a[pp, k], a[qq, k]
                a[pp, k] = cs * apk - sn * aqk
                a[qq, k] = sn * apk + cs * aqk
            for k in range(3):
                vkp, vkq = vec[k, pp], vec[k, qq]
                vec[k, pp] = cs * vkp - sn * vkq
                vec[k, qq] = sn * vkp + cs * vkq


@pjit
def artificial_stress(table, mat, rho, p, s, dim, R, work, vecs):
    """R = -eps sigma'/rho^2 for each tensile principal stress sigma' (GMS 2001);
    `work` and `vecs` are (N, 3, 3) scratch for the 3D eigen-decomposition."""
    for i in prange(rho.shape[0]):
        for a in range(3):
            for b in range(3):
                R[i, a, b] = 0.0
        eps = table[mat[i], P.ART_STRESS]
        if eps == 0.0:
            continue
        scale = -eps / (rho[i] * rho[i])
        if dim == 2:
            s1, s2, cs, sn = _principal_2d(s[i, 0, 0] - p[i], s[i, 1, 1] - p[i], s[i, 0, 1])
            r1 = scale * s1 if s1 > 0.0 else 0.0
            r2 = scale * s2 if s2 > 0.0 else 0.0
            R[i, 0, 0] = cs * cs * r1 + sn * sn * r2
            R[i, 1, 1] = sn * sn * r1 + cs * cs * r2
            R[i, 0, 1] = cs * sn * (r1 - r2)
            R[i, 1, 0] = R[i, 0, 1]
        else:
            sigma = work[i]
            vec = vecs[i]
            for a in range(3):
                for b in range(3):
                    sigma[a, b] = s[i, a, b] - (p[i] if a == b else 0.0)
            symmetric_eigen3(sigma, vec)
            for k in range(3):
                if sigma[k, k] > 0.0:
                    rk = scale * sigma[k, k]
                    for a in range(3):
                        for b in range(3):
                            R[i, a, b] += rk * vec[a, k] * vec[b, k]


@njit
def _add_outer(T, i, g, a0, a1, a2, b0, b1, b2, dim):
    """T_i += g a (x) b over the first `dim` components."""
    T[i, 0, 0] += g * a0 * b0
    T[i, 0, 1] += g * a0 * b1
    T[i, 1, 0] += g * a1 * b0
    T[i, 1, 1] += g * a1 * b1
    if dim == 3:
        T[i, 0, 2] += g * a0 * b2
        T[i, 1, 2] += g * a1 * b2
        T[i, 2, 0] += g * a2 * b0
        T[i, 2, 1] += g * a2 * b1
        T[i, 2, 2] += g * a2 * b2


@njit
def _set_identity(T, i):
    for a in range(3):
        for b in range(3):
            T[i, a, b] = 1.0 if a == b else 0.0


@njit
def _invert_or_identity(T, i, dim):
    """T_i <- T_i^-1 for a symmetric T_i, or the identity where det T_i < 0.1 (near
    singular, e.g. a lone particle or a line of particles). True where it inverted."""
    if dim == 2:
        T[i, 2, 2] = 1.0
    m00, m01, m02 = T[i, 0, 0], T[i, 0, 1], T[i, 0, 2]
    m11, m12, m22 = T[i, 1, 1], T[i, 1, 2], T[i, 2, 2]
    c00 = m11 * m22 - m12 * m12
    c01 = m02 * m12 - m01 * m22
    c02 = m01 * m12 - m02 * m11
    det = m00 * c00 + m01 * c01 + m02 * c02
    if det < 0.1:
        _set_identity(T, i)
        return False
    inv = 1.0 / det
    T[i, 0, 0] = c00 * inv
    T[i, 0, 1] = T[i, 1, 0] = c01 * inv
    T[i, 0, 2] = T[i, 2, 0] = c02 * inv
    T[i, 1, 1] = (m00 * m22 - m02 * m02) * inv
    T[i, 1, 2] = T[i, 2, 1] = (m02 * m01 - m00 * m12) * inv
    T[i, 2, 2] = (m00 * m11 - m01 * m01) * inv
    return True


@pjit
def solid_gradients(x, v, mass, rho, mat, nbr, nnb, table, kid, h, correct, with_colour,
                    minv, m_own, L, own_gradient, colour, fill):
    """Before the pair pass, for the options that need every particle's gradient there:
    L_i of each solid from its neighbours of the same material, minv_i = M_i^-1 over its
    solid neighbours (the identity unless `correct`, for fluids, and where M_i over its own
    material, in the scratch `m_own`, is near singular; `own_gradient` is true where it is
    not, so L_i is the solid's own), and, `with_colour`, for every
    particle the gradient of each solid material m's colour function,
    colour_i,m = sum_j V_j grad_i W_ij over neighbours j of material m [1/m] (it points
    into that solid near its surface); for each solid, `fill`, the fraction of its kernel
    support that particles of its own material fill (on a 2D lattice with hdx 1.3: 0.99
    inside, 0.61 on a flat surface, 0.38 at a square corner, 0.19 in a grain of 2 x 2)."""
    n, dim = x.shape
    inv_h = 1.0 / h
    f_norm = norm(kid, h, dim) * inv_h * inv_h
    radius = SUPPORT * h
    support = math.pi * radius**2 if dim == 2 else 4.0 / 3.0 * math.pi * radius**3
    for i in prange(n):
        own = 0.0
        for m in range(colour.shape[1]):
            for a in range(3):
                colour[i, m, a] = 0.0
        for a in range(3):
            for b in range(3):
                minv[i, a, b] = 0.0
                m_own[i, a, b] = 0.0
                L[i, a, b] = 0.0
        solid_i = table[mat[i], P.STRENGTH] != P.STRENGTH_NONE
        own_gradient[i] = False
        if not (solid_i or with_colour):
            _set_identity(minv, i)
            continue
        for k in range(nnb[i]):
            j = nbr[i, k]
            if table[mat[j], P.STRENGTH] == P.STRENGTH_NONE:
                continue
            same = mat[j] == mat[i]
            dx0 = x[i, 0] - x[j, 0]
            dx1 = x[i, 1] - x[j, 1]
            dx2 = x[i, 2] - x[j, 2] if dim == 3 else 0.0
            q = math.sqrt(dx0 * dx0 + dx1 * dx1 + dx2 * dx2) * inv_h
            if with_colour and q < SUPPORT and same:
                own += mass[j] / rho[j]
            g = -mass[j] / rho[j] * f_norm * shape_f(kid, q)
            if g == 0.0:
                continue
            if with_colour:
                colour[i, mat[j], 0] -= g * dx0
                colour[i, mat[j], 1] -= g * dx1
                colour[i, mat[j], 2] -= g * dx2
            if not solid_i:
                continue
            if correct:
                # M over every solid neighbour: where another body touches, it fills the support
                _add_outer(minv, i, g, dx0, dx1, dx2, dx0, dx1, dx2, dim)
            if not same:
                continue
            if correct:
                _add_outer(m_own, i, g, dx0, dx1, dx2, dx0, dx1, dx2, dim)
            _add_outer(L, i, g, v[i, 0] - v[j, 0], v[i, 1] - v[j, 1],
                       v[i, 2] - v[j, 2] if dim == 3 else 0.0, dx0, dx1, dx2, dim)
        fill[i] = (own + mass[i] / rho[i]) / support if solid_i and with_colour else 0.0
        # a gradient of its own needs its own particles to span M (not a grain of one or two)
        own_gradient[i] = correct and solid_i and _invert_or_identity(m_own, i, dim)
        if own_gradient[i]:
            _invert_or_identity(minv, i, dim)
        else:
            _set_identity(minv, i)
        if correct and solid_i:
            # where its own particles do not span M_i (a grain of one or two particles)
            # they resolve no strain: L_i = 0
            for a in range(3):
                r0, r1, r2 = L[i, a, 0], L[i, a, 1], L[i, a, 2]
                for b in range(3):
                    L[i, a, b] = (r0 * minv[i, 0, b] + r1 * minv[i, 1, b]
                                  + r2 * minv[i, 2, b]) if own_gradient[i] else 0.0


@njit
def _ipow(x, n):
    out = 1.0
    for _ in range(n):
        out *= x
    return out


@pjit
def pair_rates(x, v, mass, rho, p, c, s, R, mat, nbr, nnb, table, kid, h,
               av_alpha, av_beta, av_interface, w_dx, as_exp, correct, hourglass,
               gradients_given, minv, L, own_gradient, colour, fill, drho, acc, de, de_visc,
               de_art):
    """One pass over all pairs: continuity (+ diffusion), L of solids (unless
    `gradients_given` by solid_gradients), momentum, energy. With `correct`, solid-solid
    pairs use the corrected gradient minv_i grad_i W_ij for L, the stress forces and (as
    -tr L) the solids' continuity; with `hourglass`, they damp the relative velocity
    that the mean of L_i and L_j does not explain. `av_interface` is the viscosity of a
    fluid-solid pair: INTERFACE_PAIR, INTERFACE_NORMAL (along `colour`) or INTERFACE_NONE."""
    n, dim = x.shape
    inv_h = 1.0 / h
    w_norm = norm(kid, h, dim)
    f_norm = w_norm * inv_h * inv_h
    eta2 = 0.01 * h * h
    solid = np.empty(n, np.bool_)
    inv_rho = np.empty(n)
    vol = np.empty(n)
    for i in prange(n):
        solid[i] = table[mat[i], P.STRENGTH] != P.STRENGTH_NONE
        inv_rho[i] = 1.0 / rho[i]
        vol[i] = mass[i] * inv_rho[i]
    for i in prange(n):
        mi = mat[i]
        solid_i = solid[i]
        as_i = table[mi, P.ART_STRESS] > 0.0
        delta = table[mi, P.DIFFUSION]
        xi0, xi1 = x[i, 0], x[i, 1]
        vi0, vi1 = v[i, 0], v[i, 1]
        xi2 = x[i, 2] if dim == 3 else 0.0
        vi2 = v[i, 2] if dim == 3 else 0.0
        rho_i, p_i, c_i, inv_rho_i = rho[i], p[i], c[i], inv_rho[i]
        div = 0.0
        diffusion = 0.0
        if not gradients_given:
            for a in range(3):
                for b in range(3):
                    L[i, a, b] = 0.0
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        dei = 0.0
        dvi = 0.0
        dai = 0.0
        for k in range(nnb[i]):
            j = nbr[i, k]
            dx0 = xi0 - x[j, 0]
            dx1 = xi1 - x[j, 1]
            dx2 = xi2 - x[j, 2] if dim == 3 else 0.0
            dv0 = vi0 - v[j, 0]
            dv1 = vi1 - v[j, 1]
            dv2 = vi2 - v[j, 2] if dim == 3 else 0.0
            r2 = dx0 * dx0 + dx1 * dx1 + dx2 * dx2
            q = math.sqrt(r2) * inv_h
            F = f_norm * shape_f(kid, q)
            if F == 0.0:
                continue
            vr = dv0 * dx0 + dv1 * dx1 + dv2 * dx2
            vol_j = vol[j]
            if delta > 0.0 and mat[j] == mi:
                diffusion += vol_j * (rho[j] - rho_i) * F
            # one continuum: two solid particles of one material (other pairs meet by contact)
            both_solid = solid_i and solid[j] and mat[j] == mi
            contact = solid_i and solid[j] and mat[j] != mi
            if (both_solid or contact) and correct:
                # corrected pair directions minv x_ij
                bi0 = minv[i, 0, 0] * dx0 + minv[i, 0, 1] * dx1 + minv[i, 0, 2] * dx2
                bi1 = minv[i, 1, 0] * dx0 + minv[i, 1, 1] * dx1 + minv[i, 1, 2] * dx2
                bi2 = minv[i, 2, 0] * dx0 + minv[i, 2, 1] * dx1 + minv[i, 2, 2] * dx2
                bj0 = minv[j, 0, 0] * dx0 + minv[j, 0, 1] * dx1 + minv[j, 0, 2] * dx2
                bj1 = minv[j, 1, 0] * dx0 + minv[j, 1, 1] * dx1 + minv[j, 1, 2] * dx2
                bj2 = minv[j, 2, 0] * dx0 + minv[j, 2, 1] * dx1 + minv[j, 2, 2] * dx2
            else:
                bi0, bi1, bi2, bj0, bj1, bj2 = dx0, dx1, dx2, dx0, dx1, dx2
            if both_solid and not gradients_given:
                _add_outer(L, i, -vol_j * F, dv0, dv1, dv2, dx0, dx1, dx2, dim)
            if not own_gradient[i]:
                div += vol_j * vr * F
            elif contact:
                # the approach of another solid body: the contact's compression
                div += vol_j * (dv0 * bi0 + dv1 * bi1 + dv2 * bi2) * F
            inv_rr = inv_rho_i * inv_rho[j]
            # the viscosity acts on the approach vr_av, along (u0, u1, u2)
            u0, u1, u2, vr_av = dx0, dx1, dx2, vr
            if solid_i != solid[j] and av_interface == INTERFACE_NONE:
                vr_av = 0.0
            elif solid_i != solid[j] and av_interface == INTERFACE_NORMAL:
                # the pair's normal: the solid's colour gradient at both particles
                ms = mi if solid_i else mat[j]
                fill_s = fill[i] if solid_i else fill[j]
                m0 = colour[i, ms, 0] + colour[j, ms, 0]
                m1 = colour[i, ms, 1] + colour[j, ms, 1]
                m2 = colour[i, ms, 2] + colour[j, ms, 2]
                size = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
                if size * h > 0.05 and fill_s >= MIN_FILL:
                    m0, m1, m2 = m0 / size, m1 / size, m2 / size
                    xn = dx0 * m0 + dx1 * m1 + dx2 * m2
                    # height of the fluid particle above the solid one (n points into it)
                    above = xn if solid_i else -xn
                    if above > MIN_HEIGHT * h:
                        vr_av = (dv0 * m0 + dv1 * m1 + dv2 * m2) * xn
                        u0, u1, u2 = xn * m0, xn * m1, xn * m2
            visc = 0.0
            if vr_av < 0.0:
                mu = h * vr_av / (r2 + eta2)
                visc = (-av_alpha * 0.5 * (c_i + c[j]) * mu + av_beta * mu * mu) \
                    * 2.0 / (rho_i + rho[j])
            # (sigma_i b_i + sigma_j b_j) / (rho_i rho_j) - Pi_ij u_ij, sigma = s - p I
            f0 = -(p_i * bi0 + p[j] * bj0) * inv_rr - visc * u0
            f1 = -(p_i * bi1 + p[j] * bj1) * inv_rr - visc * u1
            f2 = -(p_i * bi2 + p[j] * bj2) * inv_rr - visc * u2
            if solid_i or solid[j]:
                f0 += (s[i, 0, 0] * bi0 + s[i, 0, 1] * bi1
                       + s[j, 0, 0] * bj0 + s[j, 0, 1] * bj1) * inv_rr
                f1 += (s[i, 1, 0] * bi0 + s[i, 1, 1] * bi1
                       + s[j, 1, 0] * bj0 + s[j, 1, 1] * bj1) * inv_rr
                if dim == 3:
                    f0 += (s[i, 0, 2] * bi2 + s[j, 0, 2] * bj2) * inv_rr
                    f1 += (s[i, 1, 2] * bi2 + s[j, 1, 2] * bj2) * inv_rr
                    f2 += (s[i, 2, 0] * bi0 + s[i, 2, 1] * bi1 + s[i, 2, 2] * bi2
                           + s[j, 2, 0] * bj0 + s[j, 2, 1] * bj1 + s[j, 2, 2] * bj2) * inv_rr
            scale = mass[j] * F
            if both_solid and hourglass > 0.0:
                # relative velocity that the mean gradient does not explain
                e0 = dv0 - 0.5 * ((L[i, 0, 0] + L[j, 0, 0]) * dx0 + (L[i, 0, 1] + L[j, 0, 1]) * dx1
                                  + (L[i, 0, 2] + L[j, 0, 2]) * dx2)
                e1 = dv1 - 0.5 * ((L[i, 1, 0] + L[j, 1, 0]) * dx0 + (L[i, 1, 1] + L[j, 1, 1]) * dx1
                                  + (L[i, 1, 2] + L[j, 1, 2]) * dx2)
                e2 = dv2 - 0.5 * ((L[i, 2, 0] + L[j, 2, 0]) * dx0 + (L[i, 2, 1] + L[j, 2, 1]) * dx1
                                  + (L[i, 2, 2] + L[j, 2, 2]) * dx2) if dim == 3 else 0.0
                kh = hourglass * (c_i + c[j]) * h * r2 / ((r2 + eta2) * (rho_i + rho[j])) * 2.0
                f0 += kh * e0
                f1 += kh * e1
                f2 += kh * e2
                dvi -= 0.5 * scale * kh * (dv0 * e0 + dv1 * e1 + dv2 * e2)
            if as_i and both_solid and mat[j] == mi:
                fn = _ipow(shape_w(kid, q) * w_norm / w_dx, as_exp)
                g0 = ((R[i, 0, 0] + R[j, 0, 0]) * dx0 + (R[i, 0, 1] + R[j, 0, 1]) * dx1) * fn
                g1 = ((R[i, 1, 0] + R[j, 1, 0]) * dx0 + (R[i, 1, 1] + R[j, 1, 1]) * dx1) * fn
                g2 = 0.0
                if dim == 3:
                    g0 += (R[i, 0, 2] + R[j, 0, 2]) * dx2 * fn
                    g1 += (R[i, 1, 2] + R[j, 1, 2]) * dx2 * fn
                    g2 = ((R[i, 2, 0] + R[j, 2, 0]) * dx0 + (R[i, 2, 1] + R[j, 2, 1]) * dx1
                          + (R[i, 2, 2] + R[j, 2, 2]) * dx2) * fn
                f0 += g0
                f1 += g1
                f2 += g2
                dai -= 0.5 * scale * (dv0 * g0 + dv1 * g1 + dv2 * g2)
            a0 += scale * f0
            a1 += scale * f1
            a2 += scale * f2
            dei -= 0.5 * scale * (dv0 * f0 + dv1 * f1 + dv2 * f2)
            dvi += 0.5 * mass[j] * visc * vr_av * F
        if own_gradient[i]:
            div -= L[i, 0, 0] + L[i, 1, 1] + L[i, 2, 2]   # corrected, own body's velocities
        drho[i] = rho_i * div - 2.0 * delta * h * table[mi, P.C_REF] * diffusion
        acc[i, 0] = a0
        acc[i, 1] = a1
        if dim == 3:
            acc[i, 2] = a2
        de[i] = dei
        de_visc[i] = dvi
        de_art[i] = dai
