# Seed 001 under uncertainty: rrr3's joint-space step (q0 = [0, pi/4, -pi/2] -> [pi, pi, pi/2],
# wn = 4 pi rad/s, zeta = 1) with computed torque full, gravity-only and decentralized, while
# every link's mass in the plant is off by up to +-20 % (each drawn on its own, uniform), the
# firmware's model staying nominal. The same 200 bodies for each controller (common random numbers).
# Criteria: rrr3_js_decentral's expect: (overshoot <= [2, 2, 5] %, settling <= 2.5 s, peak torque).
name: rrr3_ct_masses
description: seed 001's three computed-torque variants over +-20 % link masses
base: ../scenarios/rrr3_js_decentral.yaml
seed: 1
samples: 200
set:
  plant.perturb.mass_scale: [1, 1, 1]
  supervisor.velocity_limit: "off"   # gravity-only swings the arm at 2.7x the URDF's 15 rad/s (as rrr3_js_gravity)
parameters:
  - path: controller.variant
    values: [full, gravity, decentralized]
  - path: plant.perturb.mass_scale[*]
    uniform: [0.8, 1.2]
