# iiwa14 held-out validation run: another excitation (seed 2), the same plant.
# Excitation: tauq excite --robot iiwa14 --period 10 --harmonics 5 --start 0,0.6,0,-1.2,0,0.9,0 --amax 4 --seed 2
#   tauq excite --robot iiwa14: condition number 10.47 (best random start 20.57)
#   per joint over a period: q in [-0.088, 1.286] [-1.981, 0.891] [-1.081, 0.682] [-1.204, 1.001] [-0.003, 2.853] [-0.763, 1.852] [-2.940, 0.026]
#   |qd| max [1.18087, 1.18087, 1.38926, 1.04196, 1.52253, 1.83521, 1.51701] rad/s, |qdd| max [2.25913, 1.59817, 3.6773, 1.04226, 1.97299, 3.98, 1.36284] rad/s^2
#   initial: {q: [0, 0.6, 0, -1.2, 0, 0.9, 0]}
name: iiwa14_excite_check
robot: iiwa14
rate_hz: 1000
duration_s: 20
initial:
  q: [0,0.6,0,-1.2,0,0.9,0]
controller:
  kind: computed_torque
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 10
  offset: [0.566577, -0.588024, -0.153446, -0.0939227, 1.40862, 0.522114, -1.17037]
  a:
    - [-0.294227, -0.105715, 0.356727, -0.0930973, 0.136313]
    - [-0.336336, -0.141227, 0.084682, 0.14197, 0.250912]
    - [-0.227049, 0.327092, -0.425548, -0.215668, 0.541173]
    - [-0.0104074, 0.158084, -0.0409622, -0.0722604, -0.0344536]
    - [0.0281923, -0.190873, 0.39323, -0.0431888, -0.187361]
    - [-0.430028, -0.341476, -0.556807, 0.778633, 0.549677]
    - [0.459997, -0.370775, -0.0716172, -0.0337932, 0.0161885]
  b:
    - [0.319807, 0.0874889, -0.0374662, 0.224703, -0.25624]
    - [-0.837203, 0.140599, 0.00543483, -0.0328149, 0.134192]
    - [0.0104843, -0.09478, -0.184713, -0.302945, 0.388999]
    - [0.699317, 0.100352, -0.0226488, -0.15213, -0.044711]
    - [0.835242, 0.203497, 0.0387773, -0.116793, -0.178279]
    - [-0.126329, -0.254456, -0.136701, 0.220863, 0.0323784]
    - [-0.779001, -0.120701, 0.289845, 0.0148204, 0.0183175]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # plausible for the iiwa (docs/identification.md): about 1 % of each joint's rated torque
    viscous: [0.8, 0.8, 0.6, 0.6, 0.4, 0.2, 0.2]
    coulomb: [2.0, 2.0, 1.5, 1.5, 0.8, 0.4, 0.4]
sensors:
  kind: ideal
supervisor:
  encoder_stuck_s: 0  # off: unmodelled Coulomb friction holds the light distal joints at reversals
