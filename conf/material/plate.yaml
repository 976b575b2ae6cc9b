# Elastic plate of the oscillating-plate test (Gray, Monaghan & Swift 2001):
# E = 2e6 Pa, nu = 0.3975, rho = 1000 kg/m^3; K = E/(3(1-2nu)), G = E/(2(1+nu)).
description: elastic plate (GMS 2001)
density: 1000.0            # kg/m^3
shear_modulus: 7.155635e5  # Pa
strength: elastic
eos:
  kind: linear
  bulk_modulus: 3.252033e6 # Pa
artificial_stress: 0.3
