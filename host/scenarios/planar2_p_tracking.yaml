# Seed 003 (planar2): sinusoidal targets (joint 1 at 2 Hz, joint 2 at 0.5 Hz) from
# [-pi, 0] with P, gains (kp = (60, 30), kd = (10, 6), ki = (0.1, 0.1)).
# The seed: only the model-based controller tracks well.
name: planar2_p_tracking
robot: planar2
duration_s: 5
initial:
  q: [-pi, 0]
controller:
  kind: p
  kp: [60, 30]
reference:
  kind: sinusoid
  # q_d = offset + 0.5 cos(2 pi f t): starts at [-pi, 0] at rest, where the arm is
  offset: [-3.641592653589793, -0.5]   # [-pi - 0.5, -0.5]
  amplitude: [0.5, 0.5]
  freq_hz: [2, 0.5]
  phase: pi/2
sensors:
  kind: ideal
# Supervisor: seed 003 sets no velocity limit: the P loop swings at up to 1.6x the URDF's 20 rad/s.
supervisor:
  velocity_limit: off
expect:
  # the seed: the worst of the five, wobbly
  rms_joint_error_rad: {min: [0.3, 0.3]}
