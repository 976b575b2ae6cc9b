# Recommended for results: 2D plane strain, twice the draft resolution.
defaults:
  - schema
  - _self_
name: standard
dim: 2
dx: 5.0e-6
duration: 2.0e-6           # s: keeps `snakemake all` near 30 min on 2 cores
block_width: 800.0e-6
block_depth: 150.0e-6
wall_layers: 3
outflow_margin: 5
dx_3d: 20.0e-6              # m, spacing of the 3D SPH run (case pit3d, target sph_3d)
duration_3d: 1.0e-6        # s, its simulated duration
grain_spacings: 4           # spacings across the grain of the impact library (scene impact)
process_dx: 5.0e-06            # m, cells of the two-scale surface's section
flow_dx: 10.0e-06                # m, spacing of the water-only flow runs (scene flow)
flow_duration: 4.0e-06          # s, their simulated duration (the average: its second half)
process_dx_3d: 1.0e-05         # m, cells of its 3D surface
reductions:                # what this level leaves out, keyed by the speed_vs_error
                           # variant that measures it (conf/study/speed_vs_error.yaml)
  3d_20um: 2D plane strain instead of 3D
  block_1600um: block trimmed to 800 um wide (paper 2000 um)
  block_depth_300um: coating modelled 150 um deep (paper 500 um)
  duration_4us: 2 us of impact simulated instead of the experiment's minutes (scaled in time)
  standard: 5 um spacing (2x coarser than the finest run)
