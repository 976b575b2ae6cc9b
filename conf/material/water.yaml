# Water of the jet: Mie-Grueneisen EOS, paper Table 2 (from its Refs. 10, 21).
description: water
density: 1000.0            # kg/m^3
strength: none             # a fluid: no deviatoric stress, no damage
eos:
  kind: gruneisen
  C: 1480.0                # m/s
  S1: 2.56
  S2: -1.986
  S3: 0.2286
  gamma0: 0.4934
  a: 0.0                   # volume correction, not given in the paper (LS-DYNA default)
pressure_cutoff: -1.0e-5   # Pa: tension limit ("cut-off pressure 1e-5 Pa", sec. 2.2.3)
density_floor: 1.0         # x rho0: water at the cut-off does not expand further (spray keeps rho0)
density_diffusion: 0.1     # delta-SPH coefficient (Molteni & Colagrossi 2009)
# Viscosity (1e-3 Pa s; the paper prints 1e3) is not modelled: Re ~ 6e4.
