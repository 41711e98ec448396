# Seed 002 (omni3, Phantom Omni): trapezoidal joint waypoints (2 s hold, amax = 1 rad/s^2), decentralized
# PID designed from wn = 8 rad/s, zeta = 1 (Km, Tm from the robot) with the eq. 7 feedforward.
# The seed: wn = 8 was the best lab tune; errors about 0.05 rad.
name: omni3_traj_pid_ff_wn8
robot: omni3
duration_s: 12
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: pid
  wn: 8
  zeta: 1
  feedforward: true
reference:
  kind: waypoints
  profile: trapezoid
  initial_hold_s: 2
  vmax: 1
  amax: 1
  points:
    - {q: [0.5, 0.9, 0.5], hold_s: 1}
    - {q: [-0.5, 1.2, 0.0], hold_s: 1}
    - {q: [0, 0.5, 0.2], hold_s: 1}
sensors:
  kind: ideal
expect:
  max_joint_error_rad: {max: 0.25}   # 0.19 rad: the arm sags under gravity at the start; after 2 s about 0.04 (the lab: 0.05)
