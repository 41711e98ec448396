# Where exactly seed 001's decentralized computed torque stops meeting rrr3_js_decentral's expect:
# rrr3_ct_masses shows only link 3's mass matters (joint 3 overshoots past its 5 % bound); here
# link 3 alone, 1.00 .. 1.20 x its mass in steps of 0.01, the other links nominal.
name: rrr3_decentral_link3
description: seed 001's decentralized computed torque, link 3 mass x 1.00 .. 1.20
base: ../scenarios/rrr3_js_decentral.yaml
seed: 1
set:
  plant.perturb.mass_scale: [1, 1, 1]
parameters:
  - path: plant.perturb.mass_scale[2]
    linspace: [1.0, 1.2, 21]
