# Seed 001 (rrr3, L = 1 m, m = 10 kg): operational-space step to xf = [-1, -1, 0] m with the velocity limit 5 m/s.
# wn = 2 Hz = 4 pi rad/s, zeta = 1; q0 = [0, pi/4, -pi/2].
# The seed: peak EE speed below 5 m/s, within 3 mm at about 1.01 s (30 % later than rrr3_os_a).
name: rrr3_os_vlimit
robot: rrr3
duration_s: 3
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: os_id
  wn: 4*pi
  zeta: 1
  kn: 1
  vmax: 5
reference:
  kind: step
  ee: [-1, -1, 0]
sensors:
  kind: ideal
expect:
  peak_ee_speed_mps: {max: 5.05}
  time_to_within_3mm_s: {between: [0.9, 1.15]}
  final_ee_error_m: {max: 0.001}
