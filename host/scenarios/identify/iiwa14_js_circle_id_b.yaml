# Seed 000's circle (iiwa14, r = 0.1 m, cubic, 5 s) with joint-space inverse dynamics (K_P = 100, K_D = 20) fed by open-loop second-order IK,
# on a plant with joint friction (docs/identification.md). (b) the identified model (iiwa14_identified.urdf from iiwa14_excite_pass2, make identify-seeds) with its friction compensated; the plant keeps the true arm (plant.robot).
name: iiwa14_js_circle_id_b
robot: iiwa14_identified.urdf
rate_hz: 1000
duration_s: 7
initial:
  q: [0, 0.6, 0, -1.2, 0, 0.9, 0]
controller:
  kind: js_id_ik
  loop: open
  kp: 100
  kd: 20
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
supervisor:
  encoder_stuck_s: 0  # off: Coulomb stiction holds the joints the circle barely moves (a stuck-encoder false alarm)
