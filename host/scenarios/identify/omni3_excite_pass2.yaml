# omni3 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (omni3_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot omni3 --period 5 --harmonics 4 --start 0,0.5,0.2 --amax 6 --seed 1 --free-start-acceleration
#   tauq excite --robot omni3: condition number 25.41 (best random start 40.78)
#   per joint over a period: q in [0.000, 0.876] [0.102, 1.644] [-0.559, 1.216]
#   |qd| max [1.06415, 1.25605, 1.44432] rad/s, |qdd| max [2.50372, 4.59676, 4.95762] rad/s^2
#   initial: {q: [0, 0.5, 0.2]}
name: omni3_excite_pass2
robot: omni3_identified_pass1.urdf
rate_hz: 1000
duration_s: 10
initial:
  q: [0,0.5,0.2]
controller:
  kind: computed_torque
  friction: {viscous: [0.00887891083, 0.0170060219, 0.00580083657], coulomb: [0.00500678542, 0.00799926388, 0.0039999753], offset: [-3.02677818e-07, -9.1499963e-06, 1.45354926e-07], band: 0.0003}  # pass 1's identified friction: make identify-seeds rewrites this line
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 5
  offset: [0.380619, 0.845751, 0.289536]
  a:
    - [-0.299464, 0.251786, 0.105758, -0.0580802]
    - [0.489379, 0.143155, -0.154036, -0.478498]
    - [0.82231, -0.304794, -0.702387, 0.184871]
  b:
    - [0.114092, 0.550465, 0.287787, -0.027818]
    - [0.598415, -0.394164, 0.260861, -0.215212]
    - [0.0172868, 0.105717, 0.269174, -0.189425]
plant:
  robot: omni3  # the true arm
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # seed 002's F (the robot file's damping) and a small Coulomb term (docs/identification.md)
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
sensors:
  kind: ideal
