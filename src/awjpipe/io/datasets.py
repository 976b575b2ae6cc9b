"""Reading the pipeline's netCDF files whole, with a one-line error naming a missing one."""

from pathlib import Path

import xarray as xr


class InputError(ValueError):
    """An input file lacks what a stage needs."""


def read_dataset(path):
    """The netCDF file at `path`, loaded into memory and closed."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: missing")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()
