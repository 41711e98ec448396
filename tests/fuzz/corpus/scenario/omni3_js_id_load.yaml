# Seed 002 (omni3, Phantom Omni): omni3_js_id with a constant load torque tau_d = [0, 0.1, 0] N m.
# The seed: joint 1 has no steady-state error, joints 2 and 3 do (eq. 13).
name: omni3_js_id_load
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
disturbances:
  - {kind: joint_torque, value: [0, 0.1, 0]}
expect:
  rms_joint_error_rad: {max: [0.001, 1, 1]}
