# The jet's water over an elastic coating surface, time-averaged on a grid
# (src/awjpipe/scenes/production/flow.py): the carrier flow of the tracked footprint. The
# spacing and the duration are the fidelity's (fidelity.flow_dx, flow_duration).
defaults:
  - /material@materials.water: water
  - /material@materials.zro2: zro2
  # the AWJ scene's water-solid numerics, so the water slides over the coating as it
  # does there; the elastic coating stays updated-Lagrangian (docs/decisions/0031)
  - override /sph@_global_.sph: corrected_frictionless
  - _self_
name: flow
angle: 90.0                # deg, between jet axis and the original surface
speed: 300.0               # m/s, the jet's speed at the inlet
nozzle_diameter: 200.0e-6  # m
standoff: 400.0e-6         # m, inlet plane to the impact point along the axis (as scene awj)
prefill_gap: 20.0e-6       # m, the jet column at t = 0 reaches this close to the surface
half_width: 800.0e-6       # m: the coating spans |x| <= this (the process scale's half width)
surface: null              # null: flat; {x_m: [...], h_m: [...]}: a pit, linear between points
elastic_layers: 5          # spacings of elastic coating under the local surface, on the
                           # fidelity's clamped wall layers
average_from: 0.5          # fraction of the duration at which the average starts
sample_every: 5            # steps between samples of the average
cell: 2.0                  # averaging cells, in spacings
outflow_every: 10          # steps between outflow checks
materials:
  zro2:
    strength: elastic      # the flow is wanted, not the erosion (scenes/production/flow.py)
