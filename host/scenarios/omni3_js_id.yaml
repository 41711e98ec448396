# Seed 002 (omni3, Phantom Omni): the same waypoints, centralized inverse dynamics, wn = 20 rad/s, zeta = 1.
# The seed: lab errors about 0.03 rad.
name: omni3_js_id
robot: omni3
duration_s: 12
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: computed_torque
  variant: full
  wn: 20
  zeta: 1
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
  max_joint_error_rad: {max: 0.03}
