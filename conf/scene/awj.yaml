# Abrasive water jet on a ZrO2 coating (paper sec. 2.2). Resolution, block size and
# simulated duration come from the fidelity group; the case group sets the point of
# Table 3 (angle, concentration, snapshot times).
defaults:
  - awj_schema
  - /material@materials.water: water
  - /material@materials.abrasive: abrasive
  - /material@materials.zro2: zro2
  # the numerics that pass the slip, spall and plate scenes: total-Lagrangian solids
  # (docs/decisions/0031-total-lagrangian-awj-coating.md)
  - override /sph@_global_.sph: total_lagrangian_frictionless
  - _self_
name: awj
angle: 90.0                # deg, between jet axis and top surface (90 = normal)
concentration: 0.01        # NUMBER fraction abrasive / (abrasive + water), drawn per particle
speed: 300.0               # m/s, jet speed at the inlet
nozzle_diameter: 200.0e-6  # m
standoff: 400.0e-6         # m, inlet plane to impact point along the jet axis (2 nozzle
                           # diameters: the inlet must lie outside the stagnation zone)
prefill_gap: 20.0e-6       # m: at t = 0 the jet column already reaches this close to the
                           # surface (null: it starts at the inlet and flies the standoff)
abrasive_size: 1           # abrasive diameter in particle spacings (1 = one particle; a
                           # resolved grain wants scene.materials.abrasive.strength=elastic)
seed: 1                    # abrasive placement; same seed, same run, bit for bit
initial_damage: 0.0        # JH-2 damage D of the coating at t = 0 (1 = already fractured)
pit_width: 0.0             # m, a pre-cut trench in the coating (0 = flat surface) ...
pit_depth: 0.0             # m
pit_centre: 0.0            # m, ... centred at this x
lead_abrasive: false       # the front particle on the jet axis is abrasive (known impact point)
snapshots: [0.5, 1.0]      # fractions of fidelity.duration at which particles.h5 is written
materials:
  abrasive:
    # Elastic, as the paper's grains (sec. 2.2.3). A grain of one particle resolves no
    # strain, so it carries only its pressure (and no tension against the water around
    # it), but as a solid it meets the coating by contact; `strength: none` makes it a
    # fluid to the code, which damages nothing (docs/speed-vs-error.md).
    strength: elastic
    pressure_cutoff: 0.0
    density_floor: 1.0
