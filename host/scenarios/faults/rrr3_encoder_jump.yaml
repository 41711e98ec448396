# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: encoder_jump on rrr3.
# A computed-torque joint move; the fault strikes at t = 1 s while the joints cruise.
# The firmware must latch encoder_jump within 2 ticks and end in FAULT, the joints within 0.01 rad of
# where it was detected, the torque within its limits.
name: rrr3_encoder_jump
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
  - kind: encoder_jump
    t_s: 1
    joint: 1
    params: {counts: 60000}
expect:
  faults: {includes: [encoder_jump]}
  fault_detection_ticks: {max: 2}
  final_state: fault
  stopping_distance: {max: 0.01}
  peak_torque_nm: {max: 9000}  # the URDF's effort limits: never exceeded
