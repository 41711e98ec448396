# Issue 25: a category-1 stop from full speed, jerk-limited. rrr3, computed
# torque; an S-curve joint move at vmax = 2 rad/s, and STOP 1 at 1.5 s in its
# cruise. With supervisor.stop_jerk the stop is each joint's time-optimal
# change to rest under stop_decel (5 rad/s^2) and stop_jerk (50 rad/s^3), from
# the measured position and rate and the reference's acceleration; still
# monitored (following error, stop timeout, at rest). The stop starts from the
# measured rate, so the reference's velocity steps by the tracking error at
# its first tick (joint 1: 2.2 mrad/s, which the metric's 5 ms second
# difference reads as 88 rad/s^3: peak_ref_jerk 138 on joint 1); elsewhere
# the jerk is within stop_jerk (joints 2 and 3: 54 and 51 with the
# telemetry's rounding).
name: rrr3_online_stop
robot: rrr3
duration_s: 3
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
  to: [4, 3, 2]
  vmax: 2
  amax: 4
  jmax: 20
commands:
  - at: 1.5
    stop: 1
supervisor:
  stop_decel: 5
  stop_jerk: 50
  stop_timeout_s: 1
  following_error: 0.05
sensors:
  kind: ideal
expect:
  peak_ref_jerk: {max: [150, 60, 60]}
  final_state: stopped
  faults: {none: true}
