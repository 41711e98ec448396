# Seed 001 (rrr3, L = 1 m, m = 10 kg): operational-space step to xf = [-1, -0.1, 0] m.
# wn = 2 Hz = 4 pi rad/s, zeta = 1; q0 = [0, pi/4, -pi/2].
# The seed: a straight EE path, a sudden change of joint 1 velocity.
name: rrr3_os_b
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
  ee: [-1, -0.1, 0]
sensors:
  kind: ideal
# Supervisor: seed 001's move (b) passes near the base axis at 4.9x the URDF's 15 rad/s,
# where the Jacobian is near singular and Q16.16 saturates in the controller: the seed
# shows the bent path that results, so these two monitors are off.
supervisor:
  velocity_limit: off
  arithmetic: off
expect:
  final_ee_error_m: {max: 0.001}
