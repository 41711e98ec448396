# Seed 000's circle (iiwa14, r = 0.1 m, cubic, 5 s) with operational-space inverse dynamics with orientation (K_P = 400, K_D = 80), null-space damping,
# on a plant with joint friction (docs/identification.md). (b) the identified model (iiwa14_identified.urdf from iiwa14_excite_pass2, make identify-seeds) with its friction compensated; the plant keeps the true arm (plant.robot).
name: iiwa14_os_circle_id_b
robot: iiwa14_identified.urdf
rate_hz: 1000
duration_s: 7
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: os_id
  orientation: true
  kp: 400
  kd: 80
  kn: 2
  friction: model
reference:
  start_s: 0.5
  kind: circle
  radius: 0.1
  profile: cubic
  duration_s: 5
plant:
  robot: iiwa14
  friction:
    viscous: [0.8, 0.8, 0.6, 0.6, 0.4, 0.2, 0.2]
    coulomb: [2.0, 2.0, 1.5, 1.5, 0.8, 0.4, 0.4]
sensors:
  kind: ideal
