# Seed 002 (omni3): the waypoints of omni3_js_id, centralized inverse dynamics (wn = 20, zeta = 1),
# on a plant with seed 002's viscous F and a small Coulomb term (docs/identification.md). (b) the identified model (omni3_identified.urdf from omni3_excite_pass2, make identify-seeds) with its friction compensated; plant.robot keeps the true arm.
name: omni3_js_id_b
robot: omni3_identified.urdf
duration_s: 12
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: computed_torque
  variant: full
  wn: 20
  zeta: 1
  friction: model
reference:
  kind: waypoints
  profile: trapezoid
  initial_hold_s: 2
  vmax: 1
  amax: 1
  points:
    - {q: [0.5, 0.9, 0.5], hold_s: 1}
    - {q: [-0.5, 1.2, 0.0], hold_s: 1}
    - {q: [0, 0.5, 0.2], hold_s: 1}
sensors:
  kind: ideal
plant:
  robot: omni3
  friction:
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
