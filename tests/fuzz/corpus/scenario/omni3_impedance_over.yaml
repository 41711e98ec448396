# Seed 002 (omni3, Phantom Omni): impedance control (M_D = I, wn = 10 rad/s, zeta = 2) holding the start
# pose; an external force along -x from 1 s to 2 s, then released.
# The seed: over-damped: returns without overshoot.
name: omni3_impedance_over
robot: omni3
duration_s: 5
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: impedance
  md: 1
  wn: 10
  zeta: 2
reference:
  kind: step
  ee: [0, 0.20295490685230405, 0.087901432357768497]
sensors:
  kind: ideal
disturbances:
  - {kind: ee_force, value: [-0.5, 0, 0], start_s: 1, end_s: 2}
expect:
  final_ee_error_m: {max: 0.002}
