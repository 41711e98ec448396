# rrr3 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (rrr3_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot rrr3 --period 5 --harmonics 4 --start 0,0.5,-1 --amax 6 --seed 2 --free-start-acceleration
#   tauq excite --robot rrr3: condition number 4.784 (best random start 7.281)
#   per joint over a period: q in [0.000, 1.658] [-1.883, 1.978] [-1.912, 0.044]
#   |qd| max [2.24994, 3.33153, 2.31862] rad/s, |qdd| max [5.97, 5.97, 5.97] rad/s^2
#   initial: {q: [0, 0.5, -1]}
name: rrr3_excite_check_pass2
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
  offset: [0.609833, 0.111099, -0.943717]
  a:
    - [-0.538256, 0.673027, -0.141679, 0.00690781]
    - [1.86532, -1.22894, -0.616757, -0.0196293]
    - [1.10637, -0.263721, -0.0860805, -0.756566]
  b:
    - [0.324178, 0.949376, -0.356698, 0.345487]
    - [-0.973757, 0.688103, 0.215789, 0.276273]
    - [0.22221, -0.0980436, 0.103224, -0.547476]
plant:
  robot: rrr3  # the true arm
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:
    viscous: [0.8, 1.2, 0.5]
    coulomb: [1.5, 2.0, 0.7]
sensors:
  kind: ideal
