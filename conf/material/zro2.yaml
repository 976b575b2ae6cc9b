# ZrO2 top coat: JH-2 (paper Table 1, sec. 2.2.3). Values the paper does not give
# (beta, sfmax, epsi, fs, efmin) are configuration; see docs/physics.md sec. 2.
description: ZrO2 thermal barrier top coat
density: 5850.0            # kg/m^3
shear_modulus: 95.31e9     # Pa
strength: jh2              # jh2 | elastic | elastic_plastic | none
eos:
  kind: polynomial
  K1: 130.95e9             # Pa
  K2: 0.0                  # Pa
  K3: 0.0                  # Pa
jh2:
  A: 0.93
  B: 0.31
  C: 0.0
  M: 0.6
  N: 0.6
  HEL: 2.79e9              # Pa
  PHEL: 1.46e9             # Pa
  D1: 0.005
  D2: 1.0
  T: 0.2e9                 # Pa, tensile strength
  beta: 1.0                # bulking fraction, 0..1 (1.0 as in Johnson & Holmquist's AD85 set)
  sfmax: .inf              # fractured strength cap (normalised); unlimited
  epsi: 1.0                # 1/s, reference strain rate
  fs: 0.0                  # failure option: <0 tensile, >0 plastic strain, 0 none
  efmin: 1.0e-9            # floor of the fracture strain
artificial_stress: 0.3     # Gray-Monaghan-Swift epsilon
density_floor: 0.8         # x rho0: fully damaged fragments stop expanding here
