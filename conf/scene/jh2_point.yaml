# JH-2 material-point drivers through the code the SPH loop calls.
defaults:
  - /material@materials.zro2: zro2
  - _self_
name: jh2_point
strain_rate: 1.0e4         # 1/s, magnitude of the imposed strain rate
max_strain: 0.05           # compressive strain reached by the compression drivers
steps: 5000                # increments per driver
