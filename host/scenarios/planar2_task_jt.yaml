# Seed 003 (planar2): task-space setpoint with the jt Jacobian controller: q'_des
# from the task error (gain 0.6), tracked by the joint PD kp = (60, 30), kd = (10, 6)
# with model compensation.
name: planar2_task_jt
robot: planar2
duration_s: 40
initial:
  q: [0.5, 0.5]
controller:
  kind: task_jt
  kp_task: 0.6
  task_axes: [x, z]   # the arm swings in the x-z plane: y is not a task axis
  kp: [60, 30]
  kd: [10, 6]
reference:
  kind: step
  ee: [0.8, 0, -1.2]
sensors:
  kind: ideal
expect:
  final_ee_error_m: {max: 0.001}
