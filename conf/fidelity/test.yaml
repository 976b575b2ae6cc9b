# Smallest run that exercises every stage (pipeline tests); not for results.
defaults:
  - schema
  - _self_
name: test
dim: 2
dx: 10.0e-6
duration: 3.0e-7
block_width: 400.0e-6
block_depth: 60.0e-6
wall_layers: 3
outflow_margin: 5
dx_3d: 20.0e-6              # m, spacing of the 3D SPH run (case pit3d, target sph_3d)
duration_3d: 3.0e-7        # s, its simulated duration
grain_spacings: 2           # spacings across the grain of the impact library (scene impact)
process_dx: 1.0e-05            # m, cells of the two-scale surface's section
flow_dx: 20.0e-06                # m, spacing of the water-only flow runs (scene flow)
flow_duration: 1.5e-06          # s, their simulated duration (the average: its second half)
process_dx_3d: 2.0e-05         # m, cells of its 3D surface
impact_grid:                # the impact library trimmed to the least the law's fit needs
  angles: [30.0, 60.0, 90.0]
  speeds: [240.0, 360.0]
  seeds: [1]
  sizes: []
  sequence: {impacts: 2, angles: [90.0], seeds: [1]}
  bootstrap: 20
footprint_variants: [nozzle]   # the sensitivity table's rows: the nozzle's (the claims' column)
uncertainty_draws: 3           # over process.uncertainty.draws
reductions:                # not for results: every stage, in seconds
  test: 10 um spacing, 400 x 60 um block, 0.3 us of impact
