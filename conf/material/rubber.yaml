# Rubber of the colliding-rings test (Gray, Monaghan & Swift 2001):
# E = 1e7 Pa, nu = 0.3975, rho = 1 kg/m^3; K = E/(3(1-2nu)), G = E/(2(1+nu)).
description: rubber (GMS 2001 rings)
density: 1.0               # kg/m^3
shear_modulus: 3.577818e6  # Pa
strength: elastic
eos:
  kind: linear
  bulk_modulus: 1.626016e7 # Pa
artificial_stress: 0.3
