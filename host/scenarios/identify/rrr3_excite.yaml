# rrr3 excitation (issue 24) for identification: computed torque on the file's model, plant friction (viscous, Coulomb), 2 periods.
# Excitation: tauq excite --robot rrr3 --period 5 --harmonics 4 --start 0,0.5,-1 --amax 6 --seed 1
#   tauq excite --robot rrr3: condition number 6.201 (best random start 7.007)
#   per joint over a period: q in [-0.010, 3.026] [-2.518, 0.500] [-1.865, 0.347]
#   |qd| max [2.82233, 2.7787, 2.13872] rad/s, |qdd| max [4.73163, 5.97, 5.97] rad/s^2
#   initial: {q: [0, 0.5, -1]}
name: rrr3_excite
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
  offset: [1.35903, -1.00384, -0.728564]
  a:
    - [-0.632011, 0.306896, 0.378963, -0.053848]
    - [0.27763, -0.409692, 0.392079, -0.260018]
    - [1.12721, 0.0444549, -0.443283, -0.728379]
  b:
    - [1.92604, -0.20577, -0.141915, -0.272189]
    - [-1.8192, -0.553284, 0.159127, 0.612097]
    - [0.34514, 0.0565983, -0.0253487, -0.0955728]
plant:
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:
    viscous: [0.8, 1.2, 0.5]
    coulomb: [1.5, 2.0, 0.7]
sensors:
  kind: ideal
