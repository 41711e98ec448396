# Seed 000 (iiwa14, 1 kHz): the seed's circle (r = 0.1 m, centre p0 + r y, in the y-z plane) with a cubic profile,
# joint-space inverse dynamics (K_P = 100, K_D = 20) fed by open-loop second-order IK.
# The seed: errors of some centimetres.
name: iiwa14_js_circle_cubic
robot: iiwa14
rate_hz: 1000
duration_s: 7
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: js_id_ik
  loop: open
  kp: 100
  kd: 20
reference:
  start_s: 0.5
  kind: circle
  radius: 0.1
  profile: cubic
  duration_s: 5
sensors:
  kind: ideal
expect:
  # the seed's open loop drifts by some cm; tauq's exact fixed-point integration stays under 1 mm
  rms_ee_error_m: {max: 0.002}
