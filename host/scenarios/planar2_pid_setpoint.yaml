# Seed 003 (planar2, two 1 m links hanging in gravity): regulation with PID,
# kp = (60, 30), kd = (10, 6), ki = (0.1, 0.1). The seed ranks model-based best,
# PD + gravity next, P worst (never settles). The seed's text gives no
# setpoint; this one lifts the arm to horizontal and bends the elbow.
name: planar2_pid_setpoint
robot: planar2
duration_s: 5
initial:
  q: [0, 0]
controller:
  kind: pid
  kp: [60, 30]
  ki: [100, 100]   # the seed sums error samples (ki * sum e): 0.1 per sample = 100 at 1 kHz
  kd: [10, 6]
reference:
  kind: step
  q: [pi/2, -pi/4]
sensors:
  kind: ideal
expect:
  # the seed: PID reaches the target, with more overshoot than PD + gravity
  settling_time_s: {max: 5}
  overshoot_pct: {min: [25, 15]}
