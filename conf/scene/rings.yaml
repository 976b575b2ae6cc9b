# Colliding rubber rings (Gray, Monaghan & Swift 2001): tensile-instability test.
defaults:
  - /material@materials.rubber: rubber
  - _self_
name: rings
inner_radius: 0.03         # m
outer_radius: 0.04         # m
dx: 1.0e-3                 # m
gap: 0.01                  # m between the rings at t = 0
speed_fraction: 0.059      # each ring's speed / bulk sound speed
duration: 3.0e-4           # s, long enough for the first rebound
