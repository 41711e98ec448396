# rrr3 held-out validation run: another excitation (seed 2), the same plant.
# Excitation: tauq excite --robot rrr3 --period 5 --harmonics 4 --start 0,0.5,-1 --amax 6 --seed 2
#   tauq excite --robot rrr3: condition number 6.429 (best random start 7.654)
#   per joint over a period: q in [-0.880, 0.595] [-2.789, 0.519] [-1.131, 2.210]
#   |qd| max [1.56376, 3.06854, 3.20516] rad/s, |qdd| max [5.97, 5.97, 5.97] rad/s^2
#   initial: {q: [0, 0.5, -1]}
name: rrr3_excite_check
robot: rrr3
rate_hz: 1000
duration_s: 10
initial:
  q: [0,0.5,-1]
controller:
  kind: computed_torque
  wn: 20
  zeta: 1
reference:
  kind: fourier
  period_s: 5
  offset: [0.0148965, -1.05674, 0.436778]
  a:
    - [-0.756723, -0.021855, 0.0991838, 0.679394]
    - [0.536629, -0.0729005, -0.164437, -0.299291]
    - [0.988719, -0.355356, -0.235192, -0.398171]
  b:
    - [0.144139, -0.224103, -0.221982, 0.242503]
    - [-2.00799, -0.163001, -0.0867213, 0.648539]
    - [1.90888, 0.159122, -0.299899, -0.331856]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:
    viscous: [0.8, 1.2, 0.5]
    coulomb: [1.5, 2.0, 0.7]
sensors:
  kind: ideal
