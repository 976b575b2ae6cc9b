# Inviscid water sliding along a ZrO2 (JH-2) block, 2D plane strain. Closed form: the
# block stays unloaded (no stress, no damage); the velocity jump at the interface is
# not the block's strain.
defaults:
  - /material@materials.water: water
  - /material@materials.zro2: zro2
  - _self_
name: slip
speed: 300.0               # m/s, the jet speed
dx: 10.0e-6                # m, particle spacing
duration: 0.6e-6           # s: the layer slides 180 um, under half the block
layer_length: 60           # water layer, layers along the block ...
layer_depth: 6             # ... and across
block_length: 120          # ZrO2 block, layers along ...
block_depth: 15            # ... and deep
wall_layers: 4             # clamped layers under the block
