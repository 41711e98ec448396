# Not a seed experiment: rrr3 joint move with a jerk-limited S-curve, PD with
# gravity compensation, encoder sensing with friction; shows joint_move, the
# encoder sensor model and the plant options.
name: rrr3_js_move_scurve
robot: rrr3
duration_s: 4
initial:
  q: [0, pi/4, -pi/2]
controller:
  kind: pd_gravity
  kp: [4000, 4000, 2000]
  kd: [400, 400, 200]
reference:
  kind: joint_move
  to: [pi/2, pi/2, -pi/4]
  profile: scurve
  vmax: 2
  amax: 4
  jmax: 20
plant:
  substeps: 4
  friction: {viscous: 1, coulomb: 0.5}
  encoder: {counts_per_rev: 1048576, noise_counts: 1}
  seed: 7
sensors:
  kind: encoders
  cutoff_hz: 200
expect:
  max_joint_error_rad: {max: 0.05}
  torque_saturation_ticks: {max: 0}
