# @package _global_
# Table 3, case B: incidence angle 30, 45, 60, 90 deg at 1 % abrasive, 20 ms.
defaults:
  - override /scene: awj
case:
  name: B
scene:
  angle: 30.0
  concentration: 0.01
  snapshots: [0.25, 0.5, 0.75, 1.0]   # as case C, so the physically identical runs are one
hydra:
  sweeper:
    params:
      scene.angle: 30,45,60,90
