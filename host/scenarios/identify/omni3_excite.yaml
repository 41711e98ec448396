# omni3 excitation for identification (issue 24): computed torque on the file's model, plant friction, 2 periods.
# Excitation: tauq excite --robot omni3 --period 5 --harmonics 4 --start 0,0.5,0.2 --amax 6 --seed 1
#   tauq excite --robot omni3: condition number 23.14 (best random start 40.45)
#   per joint over a period: q in [-0.876, 0.000] [0.102, 1.644] [-0.594, 1.216]
#   |qd| max [0.668188, 1.53445, 1.55314] rad/s, |qdd| max [1.44791, 3.28808, 5.3457] rad/s^2
#   initial: {q: [0, 0.5, 0.2]}
name: omni3_excite
robot: omni3
rate_hz: 1000
duration_s: 10
initial:
  q: [0,0.5,0.2]
controller:
  kind: computed_torque
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 5
  offset: [-0.402172, 0.905156, 0.222931]
  a:
    - [-0.0469235, -0.0205669, 0.0516288, 0.0158616]
    - [-0.780416, 0.165696, 0.288187, 0.326533]
    - [-0.705355, 0.429683, 0.161882, 0.11379]
  b:
    - [-0.547099, 0.0236163, -0.00915304, 0.131831]
    - [0.560862, -0.0518949, 0.0191072, -0.128598]
    - [-0.295562, 0.793148, 0.0581161, -0.366271]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # seed 002's F (the robot file's damping) and a small Coulomb term (docs/identification.md)
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
sensors:
  kind: ideal
