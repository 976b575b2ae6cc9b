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
