# Seed 000 (iiwa14, 1 kHz): a straight line of 0.18 m with a cubic profile,
# joint-space inverse dynamics (K_P = 100, K_D = 20) fed by open-loop second-order IK.
# The seed: errors of some centimetres.
name: iiwa14_js_line_cubic
robot: iiwa14
rate_hz: 1000
duration_s: 6
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: js_id_ik
  loop: open
  kp: 100
  kd: 20
reference:
  start_s: 0.5
  kind: line
  to: [0.68, 0.15, 0.60]
  profile: cubic
  duration_s: 4
sensors:
  kind: ideal
expect:
  # the seed's open loop drifts by some cm; tauq's exact fixed-point integration stays under 1 mm
  rms_ee_error_m: {max: 0.002}
