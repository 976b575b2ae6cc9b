# One resolved alumina grain, carried by jet water, strikes a ZrO2 patch (2D plane
# strain; src/awjpipe/scenes/production/impact.py): the removal per impact of the two-scale model.
# The grain's resolution is the fidelity's (fidelity.grain_spacings spacings across it).
defaults:
  - /material@materials.water: water
  - /material@materials.abrasive: abrasive
  - /material@materials.zro2: zro2
  # the AWJ scene's numerics with total-Lagrangian solids under the quadratic reference
  # gradient: they pass the plate, and the patch's absorbing sides (docs/decisions/0030)
  - override /sph@_global_.sph: total_lagrangian_frictionless
  - _self_
name: impact
# 25 um: micro-abrasive blasting grit is "usually about 0.001 in" (alumina 10-50 um),
# and a waterjet's largest grain is at most a third of its bore (67 um for the 200 um
# nozzle); docs/two-scale.md, "Grain size".
grain_diameter: 25.0e-6    # m
angle: 90.0                # deg, local impact angle from the surface
speed: 300.0               # m/s, the jet's speed
seed: 1                    # where the impact falls on the coating's lattice (sub-spacing offset)
carrier_width: 2.0         # grain diameters: water beside and behind the grain (0 = a dry grain)
# 24 x 10 with absorbing sides: one doubling of either changes the seed mean of V at 30,
# 60 and 90 deg by at most 1.1 % (docs/decisions/0027)
patch_width: 24.0          # grain diameters
patch_depth: 10.0          # grain diameters (a 90 deg strike fractures about 4 below itself)
boundary: absorbing        # absorbing | clamped: the patch's bottom and sides (absorbing: dashpots
                           # matched to the coating's impedance, so the waves leave)
duration: 2.0              # after contact, in units of d / (v sin alpha)
impacts: 1                 # > 1: a sequence on one patch, rubble flushed between impacts
impact_spread: 1.0         # grain diameters: a sequence's impact points within +- this
outflow_every: 10          # steps between outflow checks
materials:
  abrasive:
    strength: elastic      # a resolved grain carries strain (paper sec. 2.2.3: G = 108 GPa)
    pressure_cutoff: 0.0
    density_floor: 1.0
