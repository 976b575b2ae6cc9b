# The numerics of the AWJ scene and the impact library (conf/scene/awj.yaml, impact.yaml):
# corrected_frictionless with the solids total-Lagrangian under the quadratic reference
# gradient, the formulation that passes the oscillating plate (docs/decisions/0030, 0031).
defaults:
  - corrected_frictionless
  - _self_
solid: total_lagrangian    # F from corrected reference gradients, first Piola-Kirchhoff forces
tl_gradient: quadratic     # exact for quadratic fields up to a free surface
