# @package _global_
# Table 3, case C: impact time 7, 14, 21, 28 ms at 30 deg and 1 %. One run whose
# snapshots at 1/4 ... 4/4 of the simulated duration stand for the four times.
defaults:
  - override /scene: awj
case:
  name: C
scene:
  angle: 30.0
  concentration: 0.01
  snapshots: [0.25, 0.5, 0.75, 1.0]
