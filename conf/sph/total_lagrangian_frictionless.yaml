# The impact library's numerics (conf/scene/impact.yaml): the AWJ scene's
# (corrected_frictionless), with the solids total-Lagrangian under the quadratic reference
# gradient, the formulation that passes the oscillating plate (docs/decisions/0030).
defaults:
  - corrected_frictionless
  - _self_
solid: total_lagrangian    # F from corrected reference gradients, first Piola-Kirchhoff forces
tl_gradient: quadratic     # exact for quadratic fields up to a free surface
