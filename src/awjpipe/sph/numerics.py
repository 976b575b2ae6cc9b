"""Numerical settings of the SPH core, validated with one-line errors."""

from dataclasses import dataclass, field

from awjpipe.checks import ConfigError, choice, integer, known_keys, number
from awjpipe.sph.choices import (AV_SWITCHES, INTERFACE_VISCOSITY, KERNELS, SOLID_FORMULATIONS,
                                STRAIN_FREE_SPEEDS, TL_GRADIENTS)


@dataclass
class Numerics:
    """Also the Hydra schema of the `sph` group (hence not frozen)."""

    kernel: str = "cubic_spline"
    hdx: float = 1.3                 # h / particle spacing
    cfl: float = 0.3                 # dt <= cfl h / (c + |v|)
    cfl_acceleration: float = 0.25   # dt <= cfl_acceleration sqrt(h / |a|)
    dt_floor: float = 1e-14          # [s]; a step below it stops the run
    pair_distance_floor: float = 0.1  # [dx]; two particles closer than this stop the run
    av_alpha: float = 1.0            # Monaghan viscosity, linear term
    av_beta: float = 2.0             # Monaghan viscosity, quadratic term
    av_switch: str = "none"          # scaling of that viscosity between solids: none | balsara
    interface_viscosity: str = "pair"  # that viscosity between a fluid and a solid
    artificial_stress_exponent: int = 4  # n of f_ij^n
    neighbour_skin: float = 0.1      # extra search radius, fraction of 2h
    gradient_correction: bool = False  # corrected kernel gradient in the solids' pair terms
    hourglass: float = 0.0           # damping of the velocity the solids' gradient misses
    threads: int = 0                 # 0 = one below solver.serial_below() particles, else all
    strain_free_speed: str = "bulk"  # CFL speed of solids with L = 0 by construction
    solid: str = "updated"           # formulation of the solids: updated | total_lagrangian
    tl_hourglass: float = 1.0        # Ganzenmueller's alpha in total-Lagrangian solids
    tl_gradient: str = "linear"      # total-Lagrangian reference gradient: linear | quadratic
    # the solid materials that stay updated-Lagrangian under solid = total_lagrangian
    updated_materials: list[str] = field(default_factory=list)


def numerics_from_config(cfg, prefix="sph") -> Numerics:
    cfg = dict(cfg or {})
    known_keys(cfg, Numerics.__dataclass_fields__, prefix)
    d = Numerics()
    return Numerics(
        kernel=choice(cfg, "kernel", prefix, KERNELS, default=d.kernel),
        hdx=number(cfg, "hdx", prefix, low=1.0, high=2.0, default=d.hdx),
        cfl=number(cfg, "cfl", prefix, low=0, high=1, low_open=True, default=d.cfl),
        cfl_acceleration=number(cfg, "cfl_acceleration", prefix, low=0, high=1, low_open=True,
                                default=d.cfl_acceleration),
        dt_floor=number(cfg, "dt_floor", prefix, low=0, low_open=True, default=d.dt_floor),
        pair_distance_floor=number(cfg, "pair_distance_floor", prefix, low=0, high=1,
                                   default=d.pair_distance_floor),
        av_alpha=number(cfg, "av_alpha", prefix, low=0, high=10, default=d.av_alpha),
        av_beta=number(cfg, "av_beta", prefix, low=0, high=10, default=d.av_beta),
        av_switch=choice(cfg, "av_switch", prefix, AV_SWITCHES, default=d.av_switch),
        interface_viscosity=choice(cfg, "interface_viscosity", prefix, INTERFACE_VISCOSITY,
                                   default=d.interface_viscosity),
        artificial_stress_exponent=integer(cfg, "artificial_stress_exponent", prefix, low=1,
                                           high=8, default=d.artificial_stress_exponent),
        neighbour_skin=number(cfg, "neighbour_skin", prefix, low=0, high=1,
                              default=d.neighbour_skin),
        gradient_correction=_flag(cfg, "gradient_correction", prefix, d.gradient_correction),
        hourglass=number(cfg, "hourglass", prefix, low=0, high=10, default=d.hourglass),
        threads=integer(cfg, "threads", prefix, low=0, high=1024, default=d.threads),
        strain_free_speed=choice(cfg, "strain_free_speed", prefix, STRAIN_FREE_SPEEDS,
                                 default=d.strain_free_speed),
        solid=choice(cfg, "solid", prefix, SOLID_FORMULATIONS, default=d.solid),
        tl_hourglass=number(cfg, "tl_hourglass", prefix, low=0, high=100,
                            default=d.tl_hourglass),
        tl_gradient=choice(cfg, "tl_gradient", prefix, TL_GRADIENTS, default=d.tl_gradient),
        updated_materials=_names(cfg, "updated_materials", prefix),
    )


def _names(cfg, key, prefix):
    value = cfg.get(key) or []
    if not (isinstance(value, (list, tuple)) and all(isinstance(v, str) and v for v in value)):
        raise ConfigError(f"{prefix}.{key}: allowed a list of material names, got {value!r}")
    return list(value)


def _flag(cfg, key, prefix, default):
    value = cfg.get(key, default)
    if not isinstance(value, bool):
        raise ConfigError(f"{prefix}.{key}: allowed true or false, got {value!r}")
    return value
