# Seed 002 under uncertainty: omni3's trapezoidal waypoints with the decentralized PID designed from
# wn = 20 rad/s, zeta = 1 and the eq. 7 feedforward, while the plant carries a payload of 0 to 0.1 kg
# (uniform) and its viscous friction is the URDF's (the F the gains were designed with:
# 0.0089, 0.017, 0.0058 N·m·s/rad) +-50 % per joint (uniform). The scenarios' plant has no friction;
# the lab's did. Criteria: omni3_traj_pid_ff's expect: (max joint error <= 0.05 rad).
name: omni3_pid_wn20_payload_friction
description: seed 002's wn = 20 PID over 0-0.1 kg payload and +-50 % friction
base: ../scenarios/omni3_traj_pid_ff.yaml
seed: 2
samples: 200
set:
  plant.friction.viscous: [0.0089, 0.017, 0.0058]
  plant.perturb.viscous: [0, 0, 0]
parameters:
  - path: plant.payload_kg
    uniform: [0, 0.1]
  - path: plant.perturb.viscous[0]
    uniform: [-0.00445, 0.00445]
  - path: plant.perturb.viscous[1]
    uniform: [-0.0085, 0.0085]
  - path: plant.perturb.viscous[2]
    uniform: [-0.0029, 0.0029]
