"""Write a particle state to HDF5 (one group of datasets, SI units in attributes)."""

from dataclasses import fields

import h5py

from awjpipe.io.atomic import atomic_path

UNITS = {"x": "m", "v": "m/s", "mass": "kg (kg/m in 2D)", "rho": "kg/m^3", "e": "J/kg",
         "s": "Pa", "p": "Pa", "c": "m/s", "damage": "1", "dp": "Pa", "eps_p": "1",
         "eps_rate": "1/s", "mat": "index", "kinematic": "flag", "pid": "id"}


def write_state(path, particles, materials, time, note=""):
    """Whole particle state at `time` [s] to `path`, atomically."""
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs["time"] = time
        f.attrs["note"] = note
        f.attrs["materials"] = [m.name for m in materials]
        for fld in fields(particles):
            ds = f.create_dataset(fld.name, data=getattr(particles, fld.name))
            ds.attrs["units"] = UNITS[fld.name]
