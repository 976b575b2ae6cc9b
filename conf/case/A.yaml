# @package _global_
# Table 3, case A: abrasive concentration 1 % and 3 % at 30 deg, 20 ms.
defaults:
  - override /scene: awj
case:
  name: A
scene:
  angle: 30.0
  concentration: 0.01
  snapshots: [0.25, 0.5, 0.75, 1.0]   # as case C, so the physically identical runs are one
hydra:
  sweeper:
    params:
      scene.concentration: 0.01,0.03
