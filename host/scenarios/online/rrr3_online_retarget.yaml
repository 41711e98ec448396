# Issue 25: a target changed at three points of a move. rrr3, computed torque;
# an S-curve joint move, then three new targets sent in RUN (0.6 s, in the
# acceleration; 1.3 s, at the cruise; 2.0 s, in the deceleration), each
# replanned from the reference's current state (q, qd, qdd: continuous).
# The reference's jerk stays within jmax = 10 rad/s^3 (measured 11.6: the
# metric's 5 ms second difference of the Q16.16 telemetry's q̇_des carries
# up to 3 LSB / (5 ms)^2 = 1.8 rad/s^3 of rounding, docs/metrics.md).
name: rrr3_online_retarget
robot: rrr3
duration_s: 5
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: computed_torque
  variant: full
  wn: 4*pi
  zeta: 1
reference:
  kind: joint_move
  profile: scurve
  to: [1.5, 0, 0]
  vmax: 1
  amax: 2
  jmax: 10
commands:
  - at: 0.6
    trajectory: {kind: joint_move, to: [0.5, 1.2, -1], vmax: 1, amax: 2, jmax: 10}
  - at: 1.3
    trajectory: {kind: joint_move, to: [-0.5, 0.5, 0], vmax: 1, amax: 2, jmax: 10}
  - at: 2.0
    trajectory: {kind: joint_move, to: [0.2, 0.2, -0.3], vmax: 1, amax: 2, jmax: 10}
sensors:
  kind: ideal
expect:
  peak_ref_jerk: {max: 12}
  max_joint_error_rad: {max: 0.01}
  final_state: run
