# Seed 000 under uncertainty: iiwa14's circle (r = 0.1 m, cubic profile) under operational-space
# inverse dynamics with orientation (K_P = 400, K_D = 80, null-space damping 2), while every link's
# mass in the plant is off by up to +-10 % (uniform, each on its own) and the end effector carries
# 0 to 2 kg (uniform) the firmware's model does not know of.
# Criteria: iiwa14_os_circle_cubic's expect: (RMS EE error <= 0.2 mm, max <= 1 mm).
name: iiwa14_os_circle_masses
description: seed 000's operational-space circle over +-10 % link masses and 0-2 kg payload
base: ../scenarios/iiwa14_os_circle_cubic.yaml
seed: 0
samples: 200
set:
  plant.perturb.mass_scale: [1, 1, 1, 1, 1, 1, 1]
parameters:
  - path: plant.perturb.mass_scale[*]
    uniform: [0.9, 1.1]
  - path: plant.payload_kg
    uniform: [0, 2]
