# iiwa14 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (iiwa14_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot iiwa14 --period 10 --harmonics 5 --start 0,0.6,0,-1.2,0,0.9,0 --amax 4 --seed 1 --free-start-acceleration
#   tauq excite --robot iiwa14: condition number 13.59 (best random start 26.64)
#   per joint over a period: q in [-0.849, 0.999] [-0.741, 1.987] [-0.423, 1.568] [-1.860, -0.583] [-1.043, 1.244] [0.681, 1.989] [-2.120, 1.467]
#   |qd| max [1.18087, 1.15703, 1.38926, 1.04196, 1.80604, 1.44707, 1.87554] rad/s, |qdd| max [2.195, 2.05323, 2.66072, 2.26406, 3.4881, 3.0319, 2.7151] rad/s^2
#   initial: {q: [0, 0.6, 0, -1.2, 0, 0.9, 0]}
name: iiwa14_excite_pass2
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
  offset: [0.0954248, 0.671181, 0.564055, -1.11646, -0.0163638, 1.45877, -0.0957365]
  a:
    - [-0.486156, 0.111654, 0.0123927, 0.196943, 0.165166]
    - [-0.647786, 0.166317, -0.044785, 0.37231, 0.153944]
    - [-0.370244, -0.495004, 0.576539, 0.0576222, 0.231087]
    - [0.30463, -0.0181845, 0.254651, -0.430291, -0.110805]
    - [0.470505, 0.134335, -0.74166, 0.206079, -0.0692577]
    - [0.0584562, 0.260785, 0.199457, -0.0200641, -0.498635]
    - [0.848817, -0.128493, -0.365166, -0.228401, -0.126757]
  b:
    - [-0.0402043, 0.0895786, 0.203464, -0.242687, 0.241114]
    - [0.202099, -0.304218, -0.159921, 0.234111, -0.0524301]
    - [0.118468, 0.370157, -0.211448, 0.415992, 0.0867199]
    - [0.0235939, -0.099109, -0.0104222, 0.062958, 0.330938]
    - [0.250088, -0.0306658, -0.09206, -0.403108, -0.567866]
    - [0.20194, 0.319143, 0.25383, -0.26045, -0.149634]
    - [-0.1978, -0.298792, 0.398216, 0.603276, 0.0174281]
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
