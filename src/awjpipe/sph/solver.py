"""Explicit time integration of the SPH system.

Second-order explicit midpoint (predictor-corrector) scheme: rates at the start of
the step give a half-step predictor, rates at the half step give the full step.
The step is the smaller of the CFL limit cfl h / (c_i + |v_i|), with each material's
own sound speed (longitudinal for solids; by default, sph.strain_free_speed = bulk, the
bulk speed for a solid whose velocity gradient is zero by construction: time_step.py),
and the acceleration limit cfl_a sqrt(h / |a_i|) (Monaghan 1992). History variables
(damage, plastic strain, bulking) are committed once per step, at the corrector.

Guards: a step below the floor, two particles closer than `pair_distance_floor`
spacings (interpenetration, which precedes the NaN of an unstable run and can
corrupt it without one), or any NaN/Inf, stops the run with a
SimulationError naming the step, time, particle id, material and quantity; the
state at the start of that step (the last good one) is restored and handed to the
`on_failure` callback, which writes it to disk.
"""

import math
import os
import time

import numba
import numpy as np

from awjpipe.checks import ConfigError
from awjpipe.jit import pjit, prange
from awjpipe.materials import params as P
from awjpipe.materials.constitutive import update_state
from awjpipe.sph.artificial_stress import artificial_stress
from awjpipe.sph.choices import AV_SWITCHES, INTERFACE_NORMAL, INTERFACE_VISCOSITY
from awjpipe.sph.equations import deviatoric_rates, pair_rates
from awjpipe.sph.fields import Gradients, Neighbours, PairState, Rates, pair_options
from awjpipe.sph.gradient_correction import solid_gradients
from awjpipe.sph.guards import FIELDS_CHECKED, first_nonfinite
from awjpipe.sph.kernels import SUPPORT, kernel_id, kernel_w
from awjpipe.sph.neighbours import CellGrid, closest_pair, max_displacement, neighbour_list
from awjpipe.sph.time_step import mark_strain_free, time_step
from awjpipe.sph.total_lagrangian import (ReferenceBodies, total_lagrangian_materials,
                                          total_lagrangian_rates)


# particles below which sph.threads = 0 runs on one thread, by OpenMP wait policy: there
# a second thread costs more than it saves (decision 0009)
SERIAL_BELOW = {"spin": 500, "passive": 4000}


def serial_below(environ=os.environ):
    """SERIAL_BELOW for this process's OMP_WAIT_POLICY. PASSIVE workers sleep at once, so
    each parallel kernel pays to wake them; otherwise (libgomp's default) they spin first."""
    policy = environ.get("OMP_WAIT_POLICY", "").strip().upper()
    return SERIAL_BELOW["passive" if policy == "PASSIVE" else "spin"]


def mass_weighted_sum(mass, values):
    """sum_i m_i values_i, without BLAS: np.dot above 10 000 particles wakes OpenBLAS's
    threads, which spin after the call on the cores numba's workers need (a 2-thread
    step of 2e4 particles took 1.8 times as long, decision 0015)."""
    return float(np.sum(mass * values))


class SimulationError(RuntimeError):
    """The run cannot continue (time step at its floor, NaN or Inf)."""


@pjit
def _advance_state(start_x, start_v, start_rho, start_e, start_s, acc, drho, de, ds, dt,
                   x, v, rho, e, s):
    """state = start + dt * rate; x drifts with the current v (read before v is updated)."""
    n, dim = x.shape
    for i in prange(n):
        for d in range(dim):
            x[i, d] = start_x[i, d] + dt * v[i, d]
            v[i, d] = start_v[i, d] + dt * acc[i, d]
        rho[i] = start_rho[i] + dt * drho[i]
        e[i] = start_e[i] + dt * de[i]
        for a in range(3):
            for b in range(3):
                s[i, a, b] = start_s[i, a, b] + dt * ds[i, a, b]


class Solver:
    """Advances a Particles set in time; one code path for 2D and 3D."""

    def __init__(self, particles, materials, dx, numerics, on_failure=None):
        if not dx > 0:
            raise ConfigError(f"dx: particle spacing must be > 0 m, got {dx!r}")
        if particles.n == 0:
            raise ConfigError("particles: the scene produced no particles")
        if particles.mat.min() < 0 or particles.mat.max() >= len(materials):
            raise ConfigError(f"particles.mat: allowed [0, {len(materials) - 1}]")
        self.particles = particles
        self.materials = list(materials)
        self.table = np.ascontiguousarray(np.stack([m.row for m in self.materials]))
        self.num = numerics
        self.dx = float(dx)
        self.h = numerics.hdx * self.dx
        self.kid = kernel_id(numerics.kernel)
        self.dim = particles.dim
        self.w_dx = kernel_w(self.kid, self.dx, self.h, self.dim)
        self.radius = SUPPORT * self.h * (1.0 + numerics.neighbour_skin)
        interface = INTERFACE_VISCOSITY[numerics.interface_viscosity]
        with_colour = interface == INTERFACE_NORMAL
        # the passes' scalar options; a pre-pass where an option needs every particle's
        # gradient or normal first
        self.options = pair_options(
            self.kid, self.h, numerics.av_alpha, numerics.av_beta, interface, self.w_dx,
            numerics.artificial_stress_exponent, numerics.gradient_correction,
            numerics.hourglass, AV_SWITCHES[numerics.av_switch],
            numerics.gradient_correction or numerics.hourglass > 0.0 or with_colour, with_colour,
            bool((self.table[:, P.DIFFUSION] > 0.0).any()),
            # total-Lagrangian bodies in contact push apart within a spacing
            self.dx if numerics.solid == "total_lagrangian" else 0.0)
        self.on_failure = on_failure
        self.t = 0.0
        self.steps = 0
        self.particle_steps = 0
        self.first_step_s = None   # wall time of step 1 [s]: it compiles or loads the kernels
        # heat booked from the artificial viscosity and the artificial stress [J] (J/m in 2D)
        self.viscous_dissipation = 0.0
        self.artificial_stress_work = 0.0
        self.dashpot_work = 0.0   # taken out by absorbing faces [J] (J/m in 2D)
        self.hourglass_work = 0.0  # of total-Lagrangian hourglass control, to heat [J]
        self.reference = None      # total-Lagrangian bodies (sph.solid)
        self.dt_history = []
        self.min_pair_distance = math.inf   # [m], over the run
        self.closest_approach = None   # where it was: step, time, both particles' ids, materials
        self.dt_limiter_counts = {"cfl": 0, "acceleration": 0, "requested": 0}
        self._width = 32 if self.dim == 2 else 128
        n = particles.n
        self._set_threads()
        self._alloc(n)
        update_state(self.table, particles.mat, particles.rho, particles.e, particles.s,
                     particles.damage, particles.dp, particles.eps_p, particles.eps_rate,
                     particles.p, particles.c, False)
        self._build_neighbours()
        bonded = total_lagrangian_materials(numerics, materials)
        if bonded[particles.mat].any():
            self.reference = ReferenceBodies(particles, self.table, self.nbr, self.nnb,
                                             self.kid, self.h, bonded, numerics.tl_gradient)
            self.body = self.reference.body_of(n)

    def __getstate__(self):
        """What a checkpoint keeps (io/checkpoint.py): all but the failure hook, which
        belongs to the process that runs."""
        return {key: value for key, value in self.__dict__.items() if key != "on_failure"}

    def resume(self, saved):
        """Continue from a checkpointed solver: its whole state, neighbour list and
        histories included, with this solver's failure hook."""
        self.__dict__.update(vars(saved))
        self._set_threads()

    def _alloc(self, n):
        dim = self.dim
        self.acc = np.zeros((n, dim))
        self.drho = np.zeros(n)
        self.de = np.zeros(n)
        self.de_visc = np.zeros(n)
        self.de_art = np.zeros(n)
        self.de_hourglass = np.zeros(n)
        self.body = np.full(n, -1, np.int64)   # total-Lagrangian body, -1 off any
        self.ds = np.zeros((n, 3, 3))
        self.L = np.zeros((n, 3, 3))
        self.minv = np.zeros((n, 3, 3))   # kernel-correction matrices (sph.gradient_correction)
        self.m_own = np.zeros((n, 3, 3))  # scratch: M over a solid's own material only
        self.own_gradient = np.zeros(n, np.bool_)   # where that spans, so L is the solid's own
        self.strain_free = np.zeros(n, np.bool_)    # solids at their bulk speed (time_step.py)
        # each solid material's colour gradient [1/m] (sph.interface_viscosity)
        self.colour = np.zeros((n, len(self.materials), 3))
        self.fill = np.zeros(n)
        self.R = np.zeros((n, 3, 3))
        self._work = np.zeros((n, 3, 3))
        self._vecs = np.zeros((n, 3, 3))

    def _set_threads(self):
        """sph.threads, or with 0 one thread below serial_below() particles and all
        above."""
        threads = self.num.threads or (1 if self.particles.n < serial_below()
                                       else numba.config.NUMBA_NUM_THREADS)
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))

    def _build_neighbours(self):
        pt = self.particles
        grid = CellGrid(pt.x, self.radius)
        pt.permute(grid.order)
        # each pair once, at its lower index (equations.pair_rates)
        self.nbr, self.nnb = neighbour_list(pt.x, grid, self.radius, self._width, half=True)
        self.stripes, self.colours = grid.stripe_bounds()
        self._width = self.nbr.shape[1]
        self._x_at_build = pt.x.copy()
        self._dashpot_rate = float(pt.dashpot.max(initial=0.0))
        if self.reference is not None:
            self.reference.locate(pt.pid)
            self.body = self.reference.body_of(pt.n)

    def add(self, new):
        """Insert particles (e.g. from an inlet); their pressure and sound speed are set."""
        update_state(self.table, new.mat, new.rho, new.e, new.s, new.damage, new.dp,
                     new.eps_p, new.eps_rate, new.p, new.c, False)
        self.particles = self.particles.extend(new)
        self._set_threads()
        self._alloc(self.particles.n)
        self._build_neighbours()

    def remove(self, mask):
        """Take out the particles where mask is true and return them."""
        gone = self.particles.subset(mask)
        self.particles = self.particles.subset(~mask)
        self._set_threads()
        self._alloc(self.particles.n)
        self._build_neighbours()
        return gone

    def _neighbours_stale(self):
        moved = max_displacement(self.particles.x, self._x_at_build)
        return 2.0 * moved > self.radius - SUPPORT * self.h

    def _neighbours(self):
        return Neighbours(self.nbr, self.nnb, self.stripes, self.colours)

    def rates(self):
        """Evaluate all rates of change at the current particle state."""
        pt = self.particles
        artificial_stress(self.table, pt.mat, pt.rho, pt.p, pt.s, self.dim, self.R,
                          self._work, self._vecs)
        state = PairState(pt.x, pt.v, pt.mass, pt.rho, pt.p, pt.c, pt.s, self.R, pt.mat,
                          self.body)
        nb = self._neighbours()
        grad = Gradients(self.minv, self.m_own, self.L, self.own_gradient, self.colour,
                         self.fill)
        opt = self.options
        if opt.gradients_given:
            solid_gradients(state, nb, self.table, opt, grad)
        rates = Rates(self.drho, self.acc, self.de, self.de_visc, self.de_art)
        pair_rates(state, nb, self.table, opt, grad, rates)
        if self.reference is not None:
            total_lagrangian_rates(self.reference, state, self.table, opt,
                                   self.num.tl_hourglass, self.L, rates, self.de_hourglass)
        deviatoric_rates(self.table, pt.mat, pt.s, self.L, self.ds, pt.eps_rate)
        if self._dashpot_rate > 0.0:
            self.acc -= pt.dashpot * pt.v
        self.acc[pt.kinematic] = 0.0

    def _advance(self, start, dt, commit):
        """Set the state to start + dt * rates; positions drift with the current v."""
        pt = self.particles
        _advance_state(start.x, start.v, start.rho, start.e, start.s, self.acc, self.drho,
                       self.de, self.ds, dt, pt.x, pt.v, pt.rho, pt.e, pt.s)
        update_state(self.table, pt.mat, pt.rho, pt.e, pt.s, pt.damage, pt.dp, pt.eps_p,
                     pt.eps_rate, pt.p, pt.c, commit)

    def step(self, dt_max=math.inf):
        """Advance one step (at most dt_max); returns the step taken [s]."""
        if self.first_step_s is not None:
            return self._step(dt_max)
        wall0 = time.perf_counter()
        dt = self._step(dt_max)
        self.first_step_s = time.perf_counter() - wall0
        return dt

    def _step(self, dt_max):
        if self._neighbours_stale():
            self._build_neighbours()
        pt = self.particles
        start = pt.copy()
        self.rates()
        if self.num.strain_free_speed == "bulk":
            mark_strain_free(pt.x, pt.mat, self._neighbours(), self.table, self.own_gradient,
                             self.options.correct, self.h, self.strain_free)
        dt, who, crit = time_step(pt.v, self.acc, pt.rho, pt.c, pt.mat, pt.kinematic,
                                  self.strain_free, self.table, self.h, self.num.cfl,
                                  self.num.cfl_acceleration)
        if not dt >= self.num.dt_floor:
            self._fail(start, self._floor_message(dt, who, crit))
        # explicit midpoint on dv/dt = -k v is stable below k dt = 2; the CFL step keeps
        # a face's k = c/dx under 2 (cfl h / c), this keeps it there for any cfl
        dt = min(dt, 1.0 / self._dashpot_rate) if self._dashpot_rate > 0.0 else dt
        if dt > dt_max:
            self.dt_limiter_counts["requested"] += 1
            dt = dt_max
        else:
            self.dt_limiter_counts["cfl" if crit == 0 else "acceleration"] += 1
            self.dt_history.append(dt)   # steps the criteria chose, not landings on t_end
        self._advance(start, 0.5 * dt, commit=False)
        self.rates()
        if self._dashpot_rate > 0.0:   # the midpoint's power, as the step applies it
            self.dashpot_work += dt * mass_weighted_sum(
                pt.mass, (pt.dashpot * pt.v**2).sum(axis=1))
        self._advance(start, dt, commit=True)
        self.viscous_dissipation += dt * mass_weighted_sum(pt.mass, self.de_visc)
        self.artificial_stress_work += dt * mass_weighted_sum(pt.mass, self.de_art)
        if self.reference is not None:
            self.hourglass_work += dt * mass_weighted_sum(pt.mass, self.de_hourglass)
            if self.reference.break_failed(pt.damage):
                self.body = self.reference.body_of(pt.n)
        bad, field = first_nonfinite(pt.x, pt.v, pt.rho, pt.e, pt.p, pt.s)
        if bad >= 0:
            self._fail(start, f"{FIELDS_CHECKED[field]} is not finite", pt.pid[bad],
                       pt.mat[bad])
        self._check_pairs(start, self.t + dt)
        self.t += dt
        self.steps += 1
        self.particle_steps += pt.n
        return dt

    def _check_pairs(self, start, t_end):
        pt = self.particles
        i, j, r = closest_pair(pt.x, self.nbr, self.nnb)
        if r < self.min_pair_distance:
            self.min_pair_distance = r
            self.closest_approach = {
                "step": self.steps + 1, "time_s": t_end,
                "ids": [int(pt.pid[i]), int(pt.pid[j])],
                "materials": [self.materials[int(pt.mat[k])].name for k in (i, j)]}
        floor = self.num.pair_distance_floor * self.dx
        if r < floor:
            self._fail(start, f"particles {int(pt.pid[i])} and {int(pt.pid[j])} are "
                       f"{r / self.dx:.3g} dx apart, below sph.pair_distance_floor = "
                       f"{self.num.pair_distance_floor:g} dx: they interpenetrate (an unstable "
                       f"run; check the artificial viscosity and the CFL factor)",
                       pt.pid[i], pt.mat[i])

    def _floor_message(self, dt, who, crit):
        pt = self.particles
        speed = float(np.linalg.norm(pt.v[who]))
        what = (f"CFL: c={pt.c[who]:.4g} m/s, |v|={speed:.4g} m/s" if crit == 0 else
                f"acceleration: |a|={np.linalg.norm(self.acc[who]):.4g} m/s^2")
        return (f"time step {dt:.4g} s below the floor {self.num.dt_floor:.4g} s, limited by "
                f"{what}", pt.pid[who], pt.mat[who])

    def _fail(self, start, message, pid=None, mat=None):
        if isinstance(message, tuple):
            message, pid, mat = message
        self.particles = start
        text = (f"step {self.steps + 1}, t={self.t:.6e} s, particle id {int(pid)} "
                f"({self.materials[int(mat)].name}): {message}")
        if self.on_failure is not None:
            self.on_failure(start, text)
        raise SimulationError(text)

    def run_until(self, t_end, callback=None):
        """Step until t_end [s], landing on it exactly; callback(solver) after each step."""
        while self.t < t_end * (1.0 - 1e-12):
            self.step(t_end - self.t)
            if callback is not None:
                callback(self)

    # energy bookkeeping [J] (J/m per unit depth in 2D)
    def kinetic_energy(self):
        pt = self.particles
        return 0.5 * mass_weighted_sum(pt.mass, (pt.v**2).sum(axis=1))

    def internal_energy(self):
        pt = self.particles
        return mass_weighted_sum(pt.mass, pt.e)

    def strain_energy(self):
        """Elastic energy stored in solids: V (s:s/(4G) + p^2/(2K))."""
        pt = self.particles
        G = self.table[pt.mat, P.SHEAR]
        K = self.table[pt.mat, P.K1]
        solid = self.table[pt.mat, P.STRENGTH] != P.STRENGTH_NONE
        vol = pt.mass / pt.rho
        dev = (pt.s**2).sum(axis=(1, 2)) / (4.0 * np.where(solid, G, 1.0))
        vol_e = pt.p**2 / (2.0 * np.where(solid, K, 1.0))
        return float(np.sum(np.where(solid, vol * (dev + vol_e), 0.0)))
