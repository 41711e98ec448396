# Seed 000 (iiwa14, 1 kHz): a straight line of 0.18 m with a trapezoid profile,
# operational-space inverse dynamics with orientation (K_Pp = K_Po = 400,
# K_Dp = K_Do = 80) and null-space damping.
# The seed: a mean error "< 0.002 mm" (plots suggest mm); goal for tauq in fixed
# point: RMS EE error <= 0.2 mm, max <= 1 mm.
name: iiwa14_os_line_trap
robot: iiwa14
rate_hz: 1000
duration_s: 6
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: os_id
  orientation: true
  kp: 400
  kd: 80
  kn: 2
reference:
  start_s: 0.5
  kind: line
  to: [0.68, 0.15, 0.60]
  profile: trapezoid
  duration_s: 4
  accel_time_s: 1
sensors:
  kind: ideal
expect:
  rms_ee_error_m: {max: 0.0002}
  max_ee_error_m: {max: 0.001}
