"""Outflow: particles that leave the domain box are removed and booked (mass,
count and energy by material, and the time of each removal), so no mass is lost
silently; coating material that leaves is eroded mass."""

import numpy as np


class Outflow:
    def __init__(self, lo, hi, material_names):
        self.lo = np.asarray(lo, float)
        self.hi = np.asarray(hi, float)
        self.names = list(material_names)
        self.mass_out = dict.fromkeys(self.names, 0.0)
        self.count_out = dict.fromkeys(self.names, 0)
        self.energy_out = 0.0
        self.history = []   # [time, mass out of each material so far...] per removal

    def apply(self, solver):
        """Remove and book the particles outside the box; returns how many left."""
        p = solver.particles
        outside = np.any((p.x < self.lo) | (p.x > self.hi), axis=1) & ~p.kinematic
        if not outside.any():
            return 0
        gone = solver.remove(outside)
        for k, name in enumerate(self.names):
            sel = gone.mat == k
            self.mass_out[name] += float(gone.mass[sel].sum())
            self.count_out[name] += int(sel.sum())
        self.energy_out += float(np.dot(gone.mass, 0.5 * (gone.v**2).sum(axis=1) + gone.e))
        self.history.append([solver.t] + [self.mass_out[n] for n in self.names])
        return gone.n
