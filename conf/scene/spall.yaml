# Plate impact and spall, 2D plane strain: a flyer (ZrO2, or the alumina abrasive)
# strikes a ZrO2 (JH-2) target as a separate body. Closed form: impact stress
# v Z_f Z_t / (Z_f + Z_t), rear-face speed twice the particle speed, spall plane
# d c_t / c_f below the rear face (d c_t / c_f = d for ZrO2 on ZrO2).
defaults:
  - /material@materials.zro2: zro2
  - /material@materials.abrasive: abrasive
  - _self_
name: spall
flyer: zro2                # zro2 | abrasive (with scene.materials.abrasive.strength=none: a pressure-only grain)
speed: 50.0                # m/s: ZrO2 on ZrO2 0.97 GPa, elastic (below HEL / Z = 144 m/s), over the spall strength
dx: 10.0e-6                # m, particle spacing
flyer_layers: 20           # flyer thickness d, in spacings (an alumina pulse under ~20 runs low)
target_layers: 60          # target thickness D, at least 3 d
width: 260                 # layers across; the lateral release reaches |y| < W/8 after the end
