#!/usr/bin/env python3
"""Writes the fault matrix of docs/safety.md: host/scenarios/faults/ROBOT_FAULT.yaml,
one scenario per injected fault kind and robot (rrr3, omni3, iiwa14), each a
computed-torque joint move with the fault injected while the joints cruise;
and host/scenarios/faults_link/ROBOT_FAULT.yaml, the same for the link faults
(frame_*), which only `tauq pil` injects (PIL is slow: those strike at
0.4 s, while the joints move, and end 0.4 s later).

    host/tools/gen_fault_scenarios.py            # (re)write the files
    host/tools/gen_fault_scenarios.py --check    # exit 1 if a file differs from what it would write
"""
import argparse
import os
import sys

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "faults")
OUT_LINK = OUT + "_link"

# Per robot: the move (rad), the time the fault strikes (the joints cruise then),
# an impact force that knocks the arm off its path,
# an encoder jump beyond 10 v per tick (counts, 2^20 per rev) and the effort limits.
ROBOTS = {
    "rrr3": dict(q0="[0, pi/4, -pi/2]", q1="[1, 1.2, -1]", vmax=1, amax=2, t_fault=1.0,
                 impact="{fx: 0, fy: 30000, fz: 0, duration_s: 0.05}", jump=60000, effort="9000"),
    "omni3": dict(q0="[-0.5, 0.5, 0.2]", q1="[0.5, 0.9, 0.5]", vmax=2, amax=4, t_fault=0.4,
                  impact="{fx: 0, fy: 0, fz: -40, duration_s: 0.05}", jump=30000, effort="0.5"),
    "iiwa14": dict(q0="[0, 0.6, 0, -1.2, 0, 0.9, 0]", q1="[0.5, 0.8, 0.3, -1.0, 0.3, 0.7, 0.3]", vmax=0.5, amax=1,
                   t_fault=0.8, impact="{fx: 0, fy: 200, fz: 0, duration_s: 0.05}", jump=20000,
                   effort="[320, 320, 176, 176, 110, 40, 40]"),
}

# kind: (joint, params, the code the run must latch, detection within ticks, stopping distance max rad).
# A dict gives a value per robot. Encoder faults stop in category 0 (brake at once); a broken drive
# cannot follow the category-1 ramp either, so those runs end in stop_failed (category 0) too, and
# which monitor sees a drive fault first depends on the arm: a falling iiwa14 link trips the
# velocity limit before the following error.
FAULTS = {
    "encoder_stuck": (1, None, "encoder_stuck", 25, 0.01),
    "encoder_jump": (1, "jump", "encoder_jump", 2, 0.01),
    "encoder_noise": (1, "{counts: 200000, duration_s: 0.05}", "encoder_jump", 5, 0.01),
    "encoder_dropout": (3, None, "encoder_status", 2, 0.01),
    "torque_loss": (2, None, {"rrr3": "following_error", "omni3": "following_error", "iiwa14": "velocity_limit"},
                    150, 0.2),
    "torque_weak": (2, "{factor: 0.2}", {"rrr3": "following_error", "omni3": "following_error",
                                          "iiwa14": "velocity_limit"}, 600, 0.2),
    "actuator_saturation": (2, {"rrr3": "{limit_fraction: 0.002}", "omni3": "{limit_fraction: 0.02}",
                                "iiwa14": "{limit_fraction: 0.02}"},
                            {"rrr3": "following_error", "omni3": "following_error", "iiwa14": "velocity_limit"},
                            150, 0.2),
    # An unmodelled payload picked up mid-move (iiwa14: its rated 14 kg); the model-based controller lags.
    "payload_change": (None, {"rrr3": "{kg: 300}", "omni3": "{kg: 0.3}", "iiwa14": "{kg: 14}"}, "following_error",
                       200, 0.2),
    "impact_force": (None, "impact", {"rrr3": "following_error", "omni3": "following_error", "iiwa14": "velocity_limit"},
                     50, 0.2),
}

# Link faults (PIL): 20 SENSOR frames lost, refused or late are 20 ms without a
# sample, beyond the 5 ms comm timeout: comm_loss when the samples return
# (a lockstep firmware sees the gap when it ends), then a category-1 stop.
# Repeated frames must be dropped by the image: no fault at all.
LINK_FAULTS = {
    "frame_drop": ("{frames: 20}", "comm_loss", 21, 0.2),
    "frame_corrupt": ("{frames: 20}", "comm_loss", 21, 0.2),
    "frame_delay": ("{ticks: 20}", "comm_loss", 21, 0.2),
    "frame_duplicate": ("{frames: 20}", None, 0, 0),
}


def per_robot(v, robot):
    return v[robot] if isinstance(v, dict) else v


def scenario(robot, kind):
    r = dict(ROBOTS[robot])
    link = kind in LINK_FAULTS
    if link:
        r["t_fault"] = 0.4
    if link:
        joint, (params, code, within, stop) = None, LINK_FAULTS[kind]
    else:
        joint, params, code, within, stop = (per_robot(v, robot) for v in FAULTS[kind])
    if params == "jump":
        params = "{counts: %d}" % r["jump"]
    elif params == "impact":
        params = r["impact"]
    if code is None:
        must = ["# The image must drop every repeat: no fault, the arm still in RUN, the torque within its limits."]
    else:
        must = ["# The firmware must latch %s within %d ticks and end in FAULT, the joints within %g rad of" % (code, within, stop),
                "# where it was detected, the torque within its limits."]
    lines = [
        "# Fault matrix (docs/safety.md), written by host/tools/gen_fault_scenarios.py: %s on %s." % (kind, robot),
        "# A computed-torque joint move; the fault strikes at t = %g s while the joints %s." % (
            r["t_fault"], "move" if link else "cruise"),
    ] + (["# A link fault: run it with tauq pil (SIL has no link)."] if link else []) + must + [
        "name: %s_%s" % (robot, kind),
        "robot: %s" % robot,
        "duration_s: %g" % (r["t_fault"] + 0.4 if link else 2.5),
        "initial:",
        "  q: %s" % r["q0"],
        "controller:",
        "  kind: computed_torque",
        "  variant: full",
        "  wn: 20",
        "  zeta: 1",
        "reference:",
        "  kind: joint_move",
        "  to: %s" % r["q1"],
        "  profile: trapezoid",
        "  vmax: %g" % r["vmax"],
        "  amax: %g" % r["amax"],
        "sensors:",
        "  kind: encoders",
        "supervisor:",
        "  following_error: 0.05",
        "faults:",
        "  - kind: %s" % kind,
        "    t_s: %g" % r["t_fault"],
    ]
    if joint is not None:
        lines.append("    joint: %d" % joint)
    if params:
        lines.append("    params: %s" % params)
    lines.append("expect:")
    if code is None:
        lines += ["  faults: {none: true}", "  final_state: run"]
    else:
        lines += [
            "  faults: {includes: [%s]}" % code,
            "  fault_detection_ticks: {max: %d}" % within,
            "  final_state: fault",
            "  stopping_distance: {max: %g}" % stop,
        ]
    lines.append("  peak_torque_nm: {max: %s}  # the URDF's effort limits: never exceeded" % r["effort"])
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare instead of writing")
    a = ap.parse_args()
    stale = []
    for robot in ROBOTS:
        for kind in list(FAULTS) + list(LINK_FAULTS):
            out = OUT_LINK if kind in LINK_FAULTS else OUT
            os.makedirs(out, exist_ok=True)
            path = os.path.join(out, "%s_%s.yaml" % (robot, kind))
            text = scenario(robot, kind)
            if a.check:
                if not os.path.exists(path) or open(path).read() != text:
                    stale.append(path)
            else:
                with open(path + ".tmp", "w") as f:
                    f.write(text)
                os.replace(path + ".tmp", path)
    if stale:
        print("out of date (run host/tools/gen_fault_scenarios.py):\n  " + "\n  ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
