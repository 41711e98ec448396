# iiwa14 excitation for identification (issue 24): computed torque on the file's model, plant friction, 2 periods.
# Excitation: tauq excite --robot iiwa14 --period 10 --harmonics 5 --start 0,0.6,0,-1.2,0,0.9,0 --amax 4 --seed 1
#   tauq excite --robot iiwa14: condition number 8.915 (best random start 13.22)
#   per joint over a period: q in [-1.310, 0.496] [-1.557, 1.888] [-1.353, 1.261] [-1.206, 1.671] [-2.853, 0.069] [-0.592, 1.770] [-1.003, 2.708]
#   |qd| max [1.18087, 1.18087, 1.38926, 1.04196, 1.79742, 1.83733, 1.76859] rad/s, |qdd| max [1.95892, 1.55864, 2.68159, 1.11545, 1.99272, 3.98, 3.98] rad/s^2
#   initial: {q: [0, 0.6, 0, -1.2, 0, 0.9, 0]}
name: iiwa14_excite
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
  offset: [-0.477578, 0.175046, -0.26596, 0.235908, -1.41866, 0.458713, 0.392791]
  a:
    - [0.453387, 0.135914, -0.338483, -0.0695813, -0.181236]
    - [0.901977, -0.290931, -0.220405, -0.225307, -0.165334]
    - [-0.411137, -0.510059, 0.332732, 0.10825, 0.480214]
    - [0.109135, 0.020145, -0.0405952, -0.00173924, -0.0869459]
    - [-0.157225, -0.100776, 0.0826423, 0.199676, -0.0243175]
    - [0.390533, 0.417554, -0.259933, -0.131758, -0.416396]
    - [0.877827, -0.567855, -0.0339051, 0.200931, -0.476998]
  b:
    - [-0.28624, -0.0209282, 0.0264617, -0.245949, 0.246502]
    - [-0.353872, 0.130141, 0.120033, -0.0839471, 0.013856]
    - [-0.345856, 0.410752, -0.0184803, -0.0406592, -0.0515142]
    - [0.949573, 0.0252744, -0.0747199, -0.0450838, -0.119125]
    - [-0.982324, -0.112151, 0.505273, -0.10033, 0.0184253]
    - [-0.351491, 0.114236, 0.383282, -0.773152, 0.413156]
    - [0.323093, 0.0857008, -0.388212, -0.183855, 0.281113]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # plausible for the iiwa (docs/identification.md): about 1 % of each joint's rated torque
    viscous: [0.8, 0.8, 0.6, 0.6, 0.4, 0.2, 0.2]
    coulomb: [2.0, 2.0, 1.5, 1.5, 0.8, 0.4, 0.4]
sensors:
  kind: ideal
supervisor:
  encoder_stuck_s: 0  # off: unmodelled Coulomb friction holds the light distal joints at reversals
