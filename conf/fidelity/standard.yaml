# Recommended for results: 2D plane strain, twice the draft resolution.
defaults:
  - schema
  - _self_
name: standard
dim: 2
dx: 5.0e-6
duration: 2.0e-6           # s: keeps `snakemake all` under 20 min on 2 cores
block_width: 800.0e-6
block_depth: 150.0e-6
wall_layers: 3
outflow_margin: 5
