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
