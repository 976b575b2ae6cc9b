# Convergence reference: 2D plane strain at 2.5 um.
defaults:
  - schema
  - _self_
name: fine
dim: 2
dx: 2.5e-6
duration: 4.0e-6
block_width: 800.0e-6
block_depth: 150.0e-6
wall_layers: 3
outflow_margin: 5
dx_3d: 10.0e-6              # m, spacing of the 3D SPH run (case pit3d, target sph_3d)
duration_3d: 2.0e-6        # s, its simulated duration
grain_spacings: 8           # spacings across the grain of the impact library (scene impact)
process_dx: 2.5e-06            # m, cells of the two-scale surface's section
flow_dx: 5.0e-06                # m, spacing of the water-only flow runs (scene flow)
flow_duration: 4.0e-06          # s, their simulated duration (the average: its second half)
process_dx_3d: 5.0e-06         # m, cells of its 3D surface
reductions:
  3d_20um: 2D plane strain instead of 3D
  block_1600um: block trimmed to 800 um wide (paper 2000 um)
  block_depth_300um: coating modelled 150 um deep (paper 500 um)
