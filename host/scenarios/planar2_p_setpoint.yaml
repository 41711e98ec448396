# Seed 003 (planar2, two 1 m links hanging in gravity): regulation with P,
# kp = (60, 30), kd = (10, 6), ki = (0.1, 0.1). The seed ranks model-based best,
# PD + gravity next, P worst (never settles). The seed's text gives no
# setpoint; this one lifts the arm to horizontal and bends the elbow.
name: planar2_p_setpoint
robot: planar2
duration_s: 5
initial:
  q: [0, 0]
controller:
  kind: p
  kp: [60, 30]
reference:
  kind: step
  q: [pi/2, -pi/4]
sensors:
  kind: ideal
# Supervisor: seed 003 sets no velocity limit: the P loop swings at up to 1.9x the URDF's 20 rad/s.
supervisor:
  velocity_limit: off
expect:
  # the seed: P oscillates and never settles
  rms_joint_error_rad: {min: [0.5, 0.5]}
  overshoot_pct: {min: [50, 0]}
