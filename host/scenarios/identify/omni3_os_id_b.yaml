# Seed 002 (omni3): the trajectory of omni3_os_traj_id, operational-space inverse dynamics,
# on a plant with seed 002's viscous F and a small Coulomb term (docs/identification.md). (b) the identified model (omni3_identified.urdf from omni3_excite_pass2, make identify-seeds) with its friction compensated; plant.robot keeps the true arm.
name: omni3_os_id_b
robot: omni3_identified.urdf
duration_s: 8
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: os_id
  wn: 20
  zeta: 1
  friction: model
  kn: 0.01
reference:
  kind: line
  start_s: 2
  to: [-0.063, 0.204, 0.207]
  profile: trapezoid
  duration_s: 5
  amax: 0.5
sensors:
  kind: ideal
plant:
  robot: omni3
  friction:
    viscous: [0.0089, 0.017, 0.0058]
    coulomb: [0.005, 0.008, 0.004]
