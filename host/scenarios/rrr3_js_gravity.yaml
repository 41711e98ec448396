# Seed 001 (rrr3, L = 1 m, m = 10 kg): joint-space step to qf = [pi, pi, pi/2], computed torque (gravity).
# wn = 2 Hz = 4 pi rad/s, zeta = 1; q0 = [0, pi/4, -pi/2].
# The seed: overshoot and oscillation, most visible on joint 1.
name: rrr3_js_gravity
robot: rrr3
duration_s: 3
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: computed_torque
  variant: gravity
  wn: 4*pi
  zeta: 1
reference:
  kind: step
  q: [pi, pi, pi/2]
sensors:
  kind: ideal
# Supervisor: seed 001 (c) has no velocity limit: gravity compensation alone swings the arm at 2.7x the URDF's 15 rad/s.
supervisor:
  velocity_limit: off
expect:
  overshoot_pct: {min: [1, 0, 0]}
  peak_torque_nm: {max: 9000}
