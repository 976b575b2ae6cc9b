# awjpipe: primary Hydra config. Pick a scene (and later a case and fidelity);
# every scene reads its materials from conf/material and numerics from conf/sph.
defaults:
  - sph: default
  - scene: water_hammer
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
