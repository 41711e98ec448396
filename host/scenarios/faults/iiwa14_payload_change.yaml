# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: payload_change on iiwa14.
# A computed-torque joint move; the fault strikes at t = 0.8 s while the joints cruise.
# The firmware must latch following_error within 200 ticks and end in FAULT, the joints within 0.2 rad of
# where it was detected, the torque within its limits.
name: iiwa14_payload_change
robot: iiwa14
duration_s: 2.5
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: computed_torque
  variant: full
  wn: 20
  zeta: 1
reference:
  kind: joint_move
  to: [0.5, 0.8, 0.3, -1.0, 0.3, 0.7, 0.3]
  profile: trapezoid
  vmax: 0.5
  amax: 1
sensors:
  kind: encoders
supervisor:
  following_error: 0.05
faults:
  - kind: payload_change
    t_s: 0.8
    params: {kg: 14}
expect:
  faults: {includes: [following_error]}
  fault_detection_ticks: {max: 200}
  final_state: fault
  stopping_distance: {max: 0.2}
  peak_torque_nm: {max: [320, 320, 176, 176, 110, 40, 40]}  # the URDF's effort limits: never exceeded
