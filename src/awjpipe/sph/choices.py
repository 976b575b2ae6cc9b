"""The names a user picks for the SPH numerics and the integer ids the jitted passes
branch on. Free of numba, so that validating a config (and building the Snakemake DAG)
does not compile or import it."""

CUBIC_SPLINE, WENDLAND_C2 = 0, 1
KERNELS = {"cubic_spline": CUBIC_SPLINE, "wendland_c2": WENDLAND_C2}

# sph.interface_viscosity: the artificial viscosity of a fluid-solid pair
INTERFACE_PAIR, INTERFACE_NORMAL, INTERFACE_NONE = 0, 1, 2
INTERFACE_VISCOSITY = {"pair": INTERFACE_PAIR, "normal": INTERFACE_NORMAL,
                       "none": INTERFACE_NONE}

# sph.av_switch: what scales the artificial viscosity of a pair of one solid
AV_SWITCH_NONE, AV_SWITCH_BALSARA = 0, 1
AV_SWITCHES = {"none": AV_SWITCH_NONE, "balsara": AV_SWITCH_BALSARA}

# sph.strain_free_speed: the CFL signal speed of a solid whose velocity gradient is zero
# by construction (sph/time_step.py)
STRAIN_FREE_SPEEDS = ("longitudinal", "bulk")

# sph.solid: the formulation of the solids (sph/total_lagrangian.py)
SOLID_FORMULATIONS = ("updated", "total_lagrangian")

# sph.tl_gradient: what a total-Lagrangian bond's reference gradient is exact for
TL_GRADIENTS = ("linear", "quadratic")
