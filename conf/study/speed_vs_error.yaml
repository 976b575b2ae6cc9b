# Speed against error (snakemake speed_vs_error). Every variant is the reference case
# (1 % abrasive) at each of `angles`, composed from `base` plus its overrides. Errors are
# taken against `reference` (the finest run) and against the variant's `baseline` (the
# same settings without the variant's one change). The spacing ladder runs 1 us of
# impact, half the standard fidelity's 2 us, so that its 2.5 um reference fits in a session.
name: speed_vs_error
angles: [30.0, 90.0]       # deg: every variant runs at each
base: [case=B, scene.concentration=0.01, fidelity=standard, fidelity.duration=1.0e-6]  # the Hydra overrides each variant starts from
reference: dx_2.5um        # the variant the errors are taken against (the finest)
default: standard            # the variant with the default fidelity's numerics
# Verification scenes run with each variant's numerics (its sph.* overrides and the
# overrides of the materials a scene has): their errors go in the table beside the
# variant's. Their geometry is in particle layers, so spacing, duration, block and
# dimension variants share the default's verification runs.
verification:
  elastic_bar: [scene=elastic_bar]
  water_hammer_zro2: [scene=water_hammer, scene.target=zro2]
  slip: [scene=slip]
  spall: [scene=spall]
variants:                  # name: {ladder, overrides[, baseline]}: one change each
  # spacing (Richardson extrapolation over 10 / 5 / 2.5 um)
  dx_20um: {ladder: spacing, overrides: [fidelity.dx=20.0e-6]}
  dx_10um: {ladder: spacing, overrides: [fidelity.dx=10.0e-6]}
  standard: {ladder: spacing, overrides: []}
  dx_2.5um: {ladder: spacing, overrides: [fidelity.dx=2.5e-6]}
  # simulated duration (at 10 um; each run's end maps to the same experiment time)
  duration_0.5us: {ladder: duration, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.duration=0.5e-6]}
  duration_2us: {ladder: duration, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.duration=2.0e-6]}
  duration_4us: {ladder: duration, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.duration=4.0e-6]}
  # 2D plane strain vs 3D (at 20 um: 3D at 10 um takes about an hour here)
  3d_20um: {ladder: dimension, baseline: dx_20um, overrides: [fidelity.dx=20.0e-6, fidelity.dim=3]}
  # kernel, numerics and time step (at 10 um)
  wendland_c2: {ladder: kernel, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph.kernel=wendland_c2]}
  # ... the plain numerics: updated-Lagrangian, no kernel correction, pair viscosity (fail the slip scene)
  uncorrected: {ladder: kernel, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph=default]}
  # ... with the pair (frictional) water-solid viscosity
  pair_viscosity: {ladder: kernel, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph.interface_viscosity=pair]}
  # ... with an updated-Lagrangian coating (the AWJ default before decision 0031)
  updated_solid: {ladder: kernel, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph.solid=updated]}
  cfl_0.15: {ladder: cfl, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph.cfl=0.15]}
  cfl_0.6: {ladder: cfl, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, sph.cfl=0.6]}
  # block trimming (at 10 um)
  block_400um: {ladder: block, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.block_width=400.0e-6]}
  block_1600um: {ladder: block, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.block_width=1600.0e-6]}
  block_depth_300um: {ladder: block, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, fidelity.block_depth=300.0e-6]}
  # physics reductions (at 10 um)
  pressure_only_abrasive: {ladder: physics, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, scene.materials.abrasive.strength=none]}
  no_density_diffusion: {ladder: physics, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, scene.materials.water.density_diffusion=0.0]}
  standoff_200um: {ladder: physics, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, scene.standoff=200.0e-6]}
  # seed scatter: the same run with other grains drawn (1 % of the particles, so a few
  # dozen one-particle grains strike in 1 us); the summary gives it beside the error
  seed_2: {ladder: seed, baseline: standard, overrides: [scene.seed=2]}
  seed_3: {ladder: seed, baseline: standard, overrides: [scene.seed=3]}
  dx_10um_seed_2: {ladder: seed, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, scene.seed=2]}
  dx_10um_seed_3: {ladder: seed, baseline: dx_10um, overrides: [fidelity.dx=10.0e-6, scene.seed=3]}
  # one 20 um grain at the jet front on its axis, no other abrasive, 0.5 us: a
  # deterministic impact whose grain stays the same size as the spacing shrinks
  # (20 um / dx spacings across), measured against its own finest run
  grain_20um_dx_20um: {ladder: single_grain, reference: grain_20um_dx_2.5um, overrides: [fidelity.dx=20.0e-6, scene.abrasive_size=1, scene.lead_abrasive=true, scene.concentration=0.0, fidelity.duration=0.5e-6]}
  grain_20um_dx_10um: {ladder: single_grain, reference: grain_20um_dx_2.5um, overrides: [fidelity.dx=10.0e-6, scene.abrasive_size=2, scene.lead_abrasive=true, scene.concentration=0.0, fidelity.duration=0.5e-6]}
  grain_20um_dx_5um: {ladder: single_grain, reference: grain_20um_dx_2.5um, overrides: [fidelity.dx=5.0e-6, scene.abrasive_size=4, scene.lead_abrasive=true, scene.concentration=0.0, fidelity.duration=0.5e-6]}
  grain_20um_dx_2.5um: {ladder: single_grain, reference: grain_20um_dx_2.5um, overrides: [fidelity.dx=2.5e-6, scene.abrasive_size=8, scene.lead_abrasive=true, scene.concentration=0.0, fidelity.duration=0.5e-6]}
# The two-scale model (docs/two-scale.md): each variant runs the whole chain on case B
# at 88 s (an impact library with the grain resolved by grain_spacings spacings, eta
# calibrated on its settings, the pits on its cells and step) on the footprints of the
# standard fidelity's SPH runs; errors against `reference`.
two_scale:
  reference: ts_finest
  default: ts_standard
  variants:
    ts_grain_2: {grain_spacings: 2}
    ts_standard: {}
    ts_grain_8: {grain_spacings: 8}
    ts_cells_10um: {process_dx: 10.0e-6, process_dx_3d: 20.0e-6}
    ts_cells_2.5um: {process_dx: 2.5e-6, process_dx_3d: 5.0e-6}
    ts_cfl_0.25: {cfl: 0.25}
    ts_updated: {solid: updated}   # the coating and grain updated-Lagrangian (the default before decision 0030)
    ts_linear_gradient: {tl_gradient: linear}   # the total-Lagrangian reference gradient exact for linear fields only
    # the former impact patch (12 x 5 grain diameters, clamped), its sequences' too
    ts_patch_12x5_clamped: {overrides: [scene.patch_width=12, scene.patch_depth=5, scene.boundary=clamped, impact.sequence.patch_width=12, impact.sequence.patch_depth=5]}
    ts_finest: {grain_spacings: 8, process_dx: 2.5e-6, process_dx_3d: 5.0e-6, cfl: 0.25}
  # V(alpha)'s error budget (snakemake error_budget): single impacts at `speed` and every
  # library angle, for `seeds`, under `default` and each of `choices` ({choice: variant});
  # each choice's pits and verdicts from its variant's library
  error_budget:
    speed: 300.0           # m/s
    seeds: [1, 2, 3, 4, 5]   # the standard error of the mean needs more than the library's 3
    default: ts_standard
    choices: {patch: ts_patch_12x5_clamped, resolution: ts_grain_8, solid: ts_updated, gradient: ts_linear_gradient}
