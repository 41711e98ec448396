# omni3 identification pass 2 (docs/identification.md): the controller's model is pass 1's identification
# (omni3_identified_pass1.urdf and its friction, compensated at the reference velocity with a 0.0003 rad/s band),
# the plant keeps the true arm; an excitation that crosses zero speed at the period boundaries (--free-start-acceleration).
# Excitation: tauq excite --robot omni3 --period 5 --harmonics 4 --start 0,0.5,0.2 --amax 6 --seed 2 --free-start-acceleration
#   tauq excite --robot omni3: condition number 24.02 (best random start 41.78)
#   per joint over a period: q in [-0.876, 0.032] [0.102, 1.644] [-0.426, 1.216]
#   |qd| max [1.36839, 1.60703, 1.37638] rad/s, |qdd| max [5.30336, 5.97, 3.53959] rad/s^2
#   initial: {q: [0, 0.5, 0.2]}
name: omni3_excite_check_pass2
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
  offset: [-0.314501, 0.775589, 0.377238]
  a:
    - [0.124035, 0.118458, 0.365403, -0.607896]
    - [0.0929154, -0.107747, 0.0825922, -0.0677605]
    - [0.785134, -0.668758, -0.247789, 0.131414]
  b:
    - [-0.367565, 0.124871, -0.288556, 0.0244021]
    - [0.762214, -0.252468, -0.149465, -0.959373]
    - [0.210765, -0.0479056, 0.125685, -0.023931]
plant:
  robot: omni3  # the true arm
  substeps: 16  # ODE is first order: its torque-to-motion error falls as 1/substeps (docs/identification.md)
  friction:  # seed 002's F (the robot file's damping) and a small Coulomb term (docs/identification.md)
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
sensors:
  kind: ideal
