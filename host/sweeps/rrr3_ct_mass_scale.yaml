# Seed 001's step again, every link's mass scaled by the same factor from 0.8 to 1.2 (steps of 0.05):
# where a controller stops meeting rrr3_js_decentral's expect: (settling <= 2.5 s, overshoot <= [2, 2, 5] %).
name: rrr3_ct_mass_scale
description: seed 001's three computed-torque variants, all link masses x 0.8 .. 1.2
base: ../scenarios/rrr3_js_decentral.yaml
seed: 1
set:
  plant.perturb.mass_scale: [1, 1, 1]
  supervisor.velocity_limit: "off"
parameters:
  - path: controller.variant
    values: [full, gravity, decentralized]
  - path: plant.perturb.mass_scale[*]
    linspace: [0.8, 1.2, 9]
