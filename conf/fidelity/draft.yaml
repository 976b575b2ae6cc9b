# Fast look (under a minute per case on 2 cores): 2D plane strain, coarse, short.
defaults:
  - schema
  - _self_
name: draft
dim: 2
dx: 10.0e-6                # m, particle spacing (20 across the nozzle)
duration: 2.0e-6           # s of simulated impact (the paper's 20 ms is scaled later)
block_width: 800.0e-6      # m, impact zone plus margin
block_depth: 150.0e-6      # m, modelled coating thickness
wall_layers: 3             # clamped layers at the bottom and sides
outflow_margin: 5          # spacings beyond the block (and above the inlet)
dx_3d: 20.0e-6              # m, spacing of the 3D SPH run (case pit3d, target sph_3d)
duration_3d: 0.5e-6        # s, its simulated duration (damage depth is the same from 0.5 to 4 us: study)
grain_spacings: 4           # spacings across the grain of the impact library (scene impact)
process_dx: 1.0e-05            # m, cells of the two-scale surface's section
flow_dx: 10.0e-06                # m, spacing of the water-only flow runs (scene flow)
flow_duration: 4.0e-06          # s, their simulated duration (the average: its second half)
process_dx_3d: 2.0e-05         # m, cells of its 3D surface
reductions:                # what this level leaves out, keyed by the speed_vs_error
                           # variant that measures it (conf/study/speed_vs_error.yaml)
  3d_20um: 2D plane strain instead of 3D
  block_1600um: block trimmed to 800 um wide (paper 2000 um)
  block_depth_300um: coating modelled 150 um deep (paper 500 um)
  duration_4us: 2 us of impact simulated instead of the experiment's minutes (scaled in time)
  dx_10um: 10 um spacing (4x coarser than the finest run)
