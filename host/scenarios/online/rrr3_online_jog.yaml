# Issue 25: jogging in velocity mode. rrr3, computed torque; the reference
# holds the start, then TRAJECTORY joint_velocity in RUN: three velocity
# targets and a stop of the jog (v = 0), each reached jerk-limited from the
# reference's current state (vmax 1, amax 2, jmax 10); the reference's jerk
# within jmax (measured 11.6 rad/s^3 with the telemetry's rounding, as in
# rrr3_online_retarget).
name: rrr3_online_jog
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
  kind: step
  q: [0, pi/4, -pi/2]
commands:
  - at: 0.5
    trajectory: {kind: joint_velocity, v: [0.5, -0.3, 0.2], vmax: 1, amax: 2, jmax: 10}
  - at: 1.5
    trajectory: {kind: joint_velocity, v: [-0.4, 0.3, 0], vmax: 1, amax: 2, jmax: 10}
  - at: 2.0
    trajectory: {kind: joint_velocity, v: [0.8, 0, -0.5], vmax: 1, amax: 2, jmax: 10}
  - at: 3.5
    trajectory: {kind: joint_velocity, v: 0, vmax: 1, amax: 2, jmax: 10}
sensors:
  kind: ideal
expect:
  peak_ref_jerk: {max: 12}
  max_joint_error_rad: {max: 0.01}
  final_state: run
