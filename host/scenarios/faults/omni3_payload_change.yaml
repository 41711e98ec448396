# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: payload_change on omni3.
# A computed-torque joint move; the fault strikes at t = 0.4 s while the joints cruise.
# The firmware must latch following_error within 200 ticks and end in FAULT, the joints within 0.2 rad of
# where it was detected, the torque within its limits.
name: omni3_payload_change
robot: omni3
duration_s: 2.5
initial:
  q: [-0.5, 0.5, 0.2]
controller:
  kind: computed_torque
  variant: full
  wn: 20
  zeta: 1
reference:
  kind: joint_move
  to: [0.5, 0.9, 0.5]
  profile: trapezoid
  vmax: 2
  amax: 4
sensors:
  kind: encoders
supervisor:
  following_error: 0.05
faults:
  - kind: payload_change
    t_s: 0.4
    params: {kg: 0.3}
expect:
  faults: {includes: [following_error]}
  fault_detection_ticks: {max: 200}
  final_state: fault
  stopping_distance: {max: 0.2}
  peak_torque_nm: {max: 0.5}  # the URDF's effort limits: never exceeded
