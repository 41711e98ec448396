# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: frame_corrupt on omni3.
# A computed-torque joint move; the fault strikes at t = 0.4 s while the joints move.
# A link fault: run it with tauq pil (SIL has no link).
# The firmware must latch comm_loss within 21 ticks and end in FAULT, the joints within 0.2 rad of
# where it was detected, the torque within its limits.
name: omni3_frame_corrupt
robot: omni3
duration_s: 0.8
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
  - kind: frame_corrupt
    t_s: 0.4
    params: {frames: 20}
expect:
  faults: {includes: [comm_loss]}
  fault_detection_ticks: {max: 21}
  final_state: fault
  stopping_distance: {max: 0.2}
  peak_torque_nm: {max: 0.5}  # the URDF's effort limits: never exceeded
