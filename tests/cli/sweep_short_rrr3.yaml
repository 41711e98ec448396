# The base scenario of the sweep tests (test_tauq_sweep*.sh): a 0.3 s rrr3 step under PD +
# gravity compensation, cheap (about 0.05 s a run), its RMS error near the bound so that
# payload and damping decide the verdict.
robot: rrr3
duration_s: 0.3
scalar: double
initial: {q: [0, 0.3, -0.3]}
controller: {kind: pd_gravity, kp: 4000, kd: 400}
reference: {kind: step, q: [0.05, 0.35, -0.25]}
sensors: {kind: ideal}
expect:
  rms_joint_error_rad: {max: 0.028}
