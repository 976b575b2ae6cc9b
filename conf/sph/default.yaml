# SPH numerics (schema: awjpipe.sph.numerics.Numerics; a wrong key is refused).
defaults:
  - schema
  - _self_
kernel: cubic_spline       # cubic_spline | wendland_c2 (at hdx 1.3 its gradient moment is 2.6 % low)
hdx: 1.3                   # smoothing length h = hdx * particle spacing
cfl: 0.3                   # dt <= cfl h / (c + |v|), c the material's own sound speed
cfl_acceleration: 0.25     # dt <= cfl_acceleration sqrt(h / |a|)
dt_floor: 1.0e-14          # s; a step below it stops the run
pair_distance_floor: 0.1   # dx; two particles closer than this stop the run (0 = off)
av_alpha: 1.0              # Monaghan artificial viscosity
av_beta: 2.0
av_switch: none            # between solids of one material: none | balsara (the viscosity fades in shear)
interface_viscosity: pair  # between a fluid and a solid: pair | normal (frictionless) | none
artificial_stress_exponent: 4   # integer n of f_ij^n (GMS 2001)
neighbour_skin: 0.1        # fraction of the 2h support added to the search radius
gradient_correction: false # corrected kernel gradient for solids: grad v, continuity, stress forces
hourglass: 0.0             # damping of solid velocity the gradient does not explain (docs/model.md, "Kernel-corrected solids")
solid: updated             # formulation of the solids: updated | total_lagrangian (docs/model.md, "Total-Lagrangian solids")
tl_hourglass: 1.0          # Ganzenmueller's alpha: total-Lagrangian bonds pulled towards what F predicts (0 = off)
tl_gradient: linear        # total-Lagrangian reference gradient exact for linear | quadratic fields (docs/model.md, "Total-Lagrangian solids")
updated_materials: []      # solid materials that stay updated-Lagrangian under solid: total_lagrangian (e.g. [abrasive])
threads: 0                 # 0 = one thread below 500 particles (4000 with PASSIVE workers), all above
strain_free_speed: bulk     # CFL speed of a solid that resolves no strain (a one-particle
                           # grain): bulk | longitudinal (bulk: 18 % fewer AWJ steps, the
                           # outputs within the seed scatter: docs/decisions/0014)
