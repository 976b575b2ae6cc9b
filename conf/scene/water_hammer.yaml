# Water column striking a rigid wall or an elastic ZrO2 block (2D plane strain).
# Closed form: rigid wall p = rho0 Us up on the water Hugoniot; ZrO2 by impedance
# match with Z = rho c_L (docs/physics.md sec. 4).
defaults:
  - /material@materials.water: water
  - /material@materials.zro2: zro2
  - _self_
name: water_hammer
target: rigid              # rigid | zro2
speed: 300.0               # m/s, impact speed of the column
dx: 5.0e-6                 # m, particle spacing
column_length: 40          # particle layers along the impact direction
column_width: 100          # particle layers across
block_depth: 60            # ZrO2 block layers (target=zro2)
wall_layers: 4             # layers of fixed particles
materials:
  zro2:
    strength: elastic      # the closed form assumes an elastic target
