# @package _global_
# Table 3, case B: incidence angle 30, 45, 60, 90 deg at 1 % abrasive, 20 ms.
defaults:
  - override /scene: awj
case:
  name: B
scene:
  angle: 30.0
  concentration: 0.01
  snapshots: [0.5, 1.0]     # the erosion rate is the slope over the second half
hydra:
  sweeper:
    params:
      scene.angle: 30,45,60,90
