# How much payload seed 002's wn = 20 rad/s PID (zeta = 1, eq. 7 feedforward) tolerates before its
# error passes the lab's 0.05 rad (omni3_traj_pid_ff's expect:): payload 0 .. 20 g in 1 g steps, the
# plant's viscous friction the URDF's (what the gains were designed with).
name: omni3_pid_wn20_payload
description: seed 002's wn = 20 PID, payload 0 .. 0.02 kg, nominal friction
base: ../scenarios/omni3_traj_pid_ff.yaml
seed: 2
set:
  plant.friction.viscous: [0.0089, 0.017, 0.0058]
parameters:
  - path: plant.payload_kg
    linspace: [0, 0.02, 21]
