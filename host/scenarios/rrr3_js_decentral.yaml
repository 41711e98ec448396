# Seed 001 (rrr3, L = 1 m, m = 10 kg): joint-space step to qf = [pi, pi, pi/2], computed torque (decentralized).
# wn = 2 Hz = 4 pi rad/s, zeta = 1; q0 = [0, pi/4, -pi/2].
# The seed: close to full compensation, a very small overshoot on joint 3
#   (the seed needed a 2 ms integration step to get there).
name: rrr3_js_decentral
robot: rrr3
duration_s: 3
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: computed_torque
  variant: decentralized
  wn: 4*pi
  zeta: 1
reference:
  kind: step
  q: [pi, pi, pi/2]
sensors:
  kind: ideal
expect:
  overshoot_pct: {max: [2, 2, 5]}
  settling_time_s: {max: 2.5}
  peak_torque_nm: {max: 9000}
