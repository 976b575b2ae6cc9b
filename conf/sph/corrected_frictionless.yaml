# Kernel-corrected solids with the frictionless water-solid viscosity: the numerics
# that pass the slip scene (docs/model.md, "Water sliding over the coating").
defaults:
  - corrected
  - _self_
interface_viscosity: normal  # the viscosity of a water-solid pair acts along the interface normal only
