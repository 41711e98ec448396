# iiwa14 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (iiwa14_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot iiwa14 --period 10 --harmonics 5 --start 0,0.6,0,-1.2,0,0.9,0 --amax 4 --seed 2 --free-start-acceleration
#   tauq excite --robot iiwa14: condition number 9.281 (best random start 19.19)
#   per joint over a period: q in [-0.824, 0.464] [-1.146, 1.987] [-1.643, 1.327] [-1.929, -0.330] [-1.229, 0.876] [-1.653, 1.973] [-0.025, 2.235]
#   |qd| max [1.18087, 1.17757, 1.38926, 1.04196, 1.80604, 1.87554, 1.87554] rad/s, |qdd| max [1.91052, 1.72742, 3.20277, 1.3966, 3.24296, 3.29468, 2.98652] rad/s^2
#   initial: {q: [0, 0.6, 0, -1.2, 0, 0.9, 0]}
name: iiwa14_excite_check_pass2
robot: iiwa14_identified_pass1.urdf
rate_hz: 1000
duration_s: 20
initial:
  q: [0,0.6,0,-1.2,0,0.9,0]
controller:
  kind: computed_torque
  friction: {viscous: [0.79957626, 0.801782041, 0.60120645, 0.599530546, 0.400941154, 0.200944209, 0.200013216], coulomb: [2.00002856, 1.99914999, 1.49909519, 1.50057187, 0.799116135, 0.399001155, 0.400086098], offset: [-9.28750935e-06, -0.000415591441, -0.000212128623, 0.000213914283, -0.000217443549, 0.000157617735, -0.000158659911], band: 0.0003}  # pass 1's identified friction: make identify-seeds rewrites this line
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 10
  offset: [-0.0966127, 0.301399, -0.11679, -1.10592, -0.0403007, 0.128678, 1.13366]
  a:
    - [0.228539, 0.0994732, -0.220949, 0.012656, -0.119718]
    - [0.842571, -0.442345, -0.163192, -0.091394, -0.14564]
    - [0.559086, -0.0407791, -0.435046, 0.301893, -0.385154]
    - [-0.40011, 0.321542, 0.0430467, 0.18538, -0.149858]
    - [-0.0255398, -0.1124, 0.232163, 0.410427, -0.50465]
    - [-0.706353, 0.233206, 0.381538, 0.336539, -0.244929]
    - [0.325943, -0.308613, -0.05847, 0.056462, -0.0153218]
  b:
    - [-0.164431, 0.201712, -0.338669, 0.370708, 0.115422]
    - [-0.0794612, 0.113801, -0.239855, -0.323026, -0.0217381]
    - [-0.357253, 0.216809, 0.572395, -0.0393534, -0.0274645]
    - [-0.0379693, 0.0509268, 0.252227, -0.0362073, -0.0170394]
    - [-0.286123, 0.671165, -0.228685, -0.0142458, 0.0250454]
    - [-0.590644, 0.43399, -0.204358, 0.143478, -0.393688]
    - [0.511684, 0.381852, 0.486487, -0.17223, -0.547071]
plant:
  robot: iiwa14  # the true arm
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # plausible for the iiwa (docs/identification.md): about 1 % of each joint's rated torque
    viscous: [0.8, 0.8, 0.6, 0.6, 0.4, 0.2, 0.2]
    coulomb: [2.0, 2.0, 1.5, 1.5, 0.8, 0.4, 0.4]
sensors:
  kind: ideal
supervisor:
  encoder_stuck_s: 0  # off: unmodelled Coulomb friction holds the light distal joints at reversals
