# rrr3 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (rrr3_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot rrr3 --period 5 --harmonics 4 --start 0,0.5,-1 --amax 6 --seed 1 --free-start-acceleration
#   tauq excite --robot rrr3: condition number 5.112 (best random start 9.584)
#   per joint over a period: q in [-0.092, 1.027] [-2.495, 0.508] [-2.457, -0.210]
#   |qd| max [1.68682, 3.36262, 2.21652] rad/s, |qdd| max [5.97, 5.97, 5.97] rad/s^2
#   initial: {q: [0, 0.5, -1]}
name: rrr3_excite_pass2
robot: rrr3_identified_pass1.urdf
rate_hz: 1000
duration_s: 10
initial:
  q: [0,0.5,-1]
controller:
  kind: computed_torque
  friction: {viscous: [0.797249464, 1.20490563, 0.503701383], coulomb: [1.50602171, 1.98999129, 0.694501559], offset: [0.000234294423, 0.0035398227, 0.00149164346], band: 0.0003}  # pass 1's identified friction: make identify-seeds rewrites this line
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 5
  offset: [0.360751, -0.967035, -1.30901]
  a:
    - [0.523762, 0.0555741, -0.213086, -0.36625]
    - [-0.406557, 0.523064, -0.24827, 0.131763]
    - [1.03898, -0.141771, -0.397341, -0.499871]
  b:
    - [0.233407, 0.0179329, 0.859951, -0.302765]
    - [-1.73416, -0.937554, 0.768108, 0.413478]
    - [-0.534031, -0.23818, 0.525731, 0.358249]
plant:
  robot: rrr3  # the true arm
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:
    viscous: [0.8, 1.2, 0.5]
    coulomb: [1.5, 2.0, 0.7]
sensors:
  kind: ideal
