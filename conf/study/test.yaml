# The smallest study that exercises every part of speed_vs_error (pipeline tests).
name: test
angles: [90.0]             # deg: every variant runs at each
base: [case=B, scene.concentration=0.01, fidelity=test]  # the Hydra overrides each variant starts from
reference: dx_5um          # the variant the errors are taken against (the finest)
default: test
verification:
  elastic_bar: [scene=elastic_bar]
variants:                  # name: {ladder, overrides[, baseline]}: one change each
  dx_20um: {ladder: spacing, overrides: [fidelity.dx=20.0e-6]}
  test: {ladder: spacing, overrides: []}
  dx_5um: {ladder: spacing, overrides: [fidelity.dx=5.0e-6]}
  cfl_0.15: {ladder: cfl, baseline: test, overrides: [sph.cfl=0.15]}
  no_artificial_viscosity: {ladder: physics, baseline: test, overrides: [sph.av_alpha=0.0, sph.av_beta=0.0, scene.speed=600.0]}
two_scale:
  reference: ts_fine
  default: ts_test
  variants:
    ts_test: {}
    ts_fine: {process_dx: 5.0e-6, cfl: 0.25}
    ts_updated: {solid: updated}   # updated-Lagrangian solids
  error_budget:            # at a library speed, so that seed 1 shares the library's runs
    speed: 360.0           # m/s
    seeds: [1, 2]
    default: ts_test
    choices: {solid: ts_updated}
