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
