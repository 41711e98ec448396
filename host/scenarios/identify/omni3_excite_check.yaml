# omni3 held-out validation run: another excitation (seed 2), the same plant.
# Excitation: tauq excite --robot omni3 --period 5 --harmonics 4 --start 0,0.5,0.2 --amax 6 --seed 2
#   tauq excite --robot omni3: condition number 25.79 (best random start 36.3)
#   per joint over a period: q in [-0.876, 0.424] [0.102, 1.644] [0.200, 1.216]
#   |qd| max [1.35015, 1.52215, 0.885538] rad/s, |qdd| max [4.88837, 3.25128, 1.40797] rad/s^2
#   initial: {q: [0, 0.5, 0.2]}
name: omni3_excite_check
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
  offset: [-0.127479, 0.843676, 0.701924]
  a:
    - [0.453333, -0.450324, -0.174422, 0.171413]
    - [0.763736, -0.13718, -0.299997, -0.326559]
    - [0.0278525, -0.0463431, 0.030913, -0.0124225]
  b:
    - [0.0971162, -0.626154, -0.112687, 0.373313]
    - [0.41953, 0.172727, -0.179699, -0.0564719]
    - [0.68052, 0.0377406, -0.146773, -0.0789203]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # seed 002's F (the robot file's damping) and a small Coulomb term (docs/identification.md)
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
sensors:
  kind: ideal
