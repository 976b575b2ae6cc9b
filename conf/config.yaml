# awjpipe: primary Hydra config. Pick a scene, or a case of the paper's Table 3
# (which selects the awj scene), and a fidelity; every scene reads its materials
# from conf/material and its numerics from conf/sph.
defaults:
  - sph: default
  - scene: water_hammer
  - case: null
  - fidelity: draft
  - analysis: default
  - _self_

hydra:
  run:
    dir: results/scenes/${scene.name}/${hydra.job.override_dirname}
  sweep:
    dir: results/scenes
    subdir: ${scene.name}/${hydra.job.override_dirname}
  job:
    chdir: false
    config:
      override_dirname:
        exclude_keys: [scene]
