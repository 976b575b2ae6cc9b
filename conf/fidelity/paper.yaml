# The paper's full 3D block (2000 x 2000 x 500 um); hours on a laptop.
defaults:
  - schema
  - _self_
name: paper
dim: 3
dx: 10.0e-6
duration: 4.0e-6
block_width: 2000.0e-6
block_depth: 500.0e-6
wall_layers: 3
outflow_margin: 5
dx_3d: 10.0e-6              # m, spacing of the 3D SPH run (case pit3d, target sph_3d)
duration_3d: 4.0e-6        # s, its simulated duration
grain_spacings: 8           # spacings across the grain of the impact library (scene impact)
process_dx: 2.5e-06            # m, cells of the two-scale surface's section
flow_dx: 5.0e-06                # m, spacing of the water-only flow runs (scene flow)
flow_duration: 4.0e-06          # s, their simulated duration (the average: its second half)
process_dx_3d: 5.0e-06         # m, cells of its 3D surface
reductions:                # what this level leaves out, keyed by the speed_vs_error variant
  duration_4us: 4 us of impact simulated instead of the paper's 7-28 ms (scaled in time)
