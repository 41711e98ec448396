# Seed 001 (rrr3, L = 1 m, m = 10 kg): operational-space step to xf = [-1, -1, 0] m.
# wn = 2 Hz = 4 pi rad/s, zeta = 1; q0 = [0, pi/4, -pi/2].
# The seed: a straight EE path, no overshoot, peak EE speed about 12 m/s.
name: rrr3_os_a
robot: rrr3
duration_s: 3
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: os_id
  wn: 4*pi
  zeta: 1
  kn: 1
reference:
  kind: step
  ee: [-1, -1, 0]
sensors:
  kind: ideal
# Supervisor: seed 001's operational-space move (a) has no joint velocity limit: 1.3x the URDF's 15 rad/s.
supervisor:
  velocity_limit: off
expect:
  peak_ee_speed_mps: {between: [9, 15]}
  final_ee_error_m: {max: 0.001}
