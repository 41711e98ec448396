# Seed 002 (omni3, Phantom Omni): operational-space trapezoid (T = 5 s, amax = 0.5 m/s^2) after 2 s at rest,
# operational-space inverse dynamics.
# The seed: the EE follows the planned straight line.
name: omni3_os_traj_id
robot: omni3
duration_s: 8
initial:
  q: [0, 0.5, 0.2]
controller:
  kind: os_id
  wn: 20
  zeta: 1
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
expect:
  max_ee_error_m: {max: 0.005}
  final_ee_error_m: {max: 0.001}
