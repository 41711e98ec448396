# Seed 003 (planar2, two 1 m links hanging in gravity): regulation with PD + gravity,
# kp = (60, 30), kd = (10, 6), ki = (0.1, 0.1). The seed ranks model-based best,
# PD + gravity next, P worst (never settles). The seed's text gives no
# setpoint; this one lifts the arm to horizontal and bends the elbow.
name: planar2_pdg_setpoint
robot: planar2
duration_s: 5
initial:
  q: [0, 0]
controller:
  kind: pd_gravity
  kp: [60, 30]
  kd: [10, 6]
reference:
  kind: step
  q: [pi/2, -pi/4]
sensors:
  kind: ideal
expect:
  # the seed: PD + gravity reaches it, faster and with less overshoot than PID
  settling_time_s: {max: 2.5}
  overshoot_pct: {max: [25, 10]}
