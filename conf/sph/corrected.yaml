# Kernel-corrected SPH for solids with hourglass damping (docs/model.md, "Kernel-corrected solids"):
# the default numerics with two switches on.
defaults:
  - default
  - _self_
gradient_correction: true  # corrected grad W in grad v, the solids' continuity and stress forces
hourglass: 1.0             # damping of the solid velocity the gradient does not explain
