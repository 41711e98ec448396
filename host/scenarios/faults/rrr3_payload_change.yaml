# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: payload_change on rrr3.
# A computed-torque joint move; the fault strikes at t = 1 s while the joints cruise.
# The firmware must latch following_error within 200 ticks and end in FAULT, the joints within 0.2 rad of
# where it was detected, the torque within its limits.
name: rrr3_payload_change
robot: rrr3
duration_s: 2.5
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: computed_torque
  variant: full
  wn: 20
  zeta: 1
reference:
  kind: joint_move
  to: [1, 1.2, -1]
  profile: trapezoid
  vmax: 1
  amax: 2
sensors:
  kind: encoders
supervisor:
  following_error: 0.05
faults:
  - kind: payload_change
    t_s: 1
    params: {kg: 300}
expect:
  faults: {includes: [following_error]}
  fault_detection_ticks: {max: 200}
  final_state: fault
  stopping_distance: {max: 0.2}
  peak_torque_nm: {max: 9000}  # the URDF's effort limits: never exceeded
