#!/usr/bin/env bash
# Tests of `tauq plot` (host/cli/plot_command.cpp, host/report/run_record.cpp,
# host/plot/tauq_plot.py) through the built binary, on short SIL runs of every
# scenario kind (joint-space step, joint trajectory with PID, Cartesian
# operational-space, impedance, task-space Jacobian): all figures are
# written and none is blank (pixel variance and ink, checked in Python; the
# checker itself is shown to reject a blank image), the comparison overlay of
# several runs, `tauq report` on a small suite output (links, comparisons,
# an errored run), and bad input (missing directory or file, missing column,
# empty log, bad number, runs of different robots, no interpreter): exit 2,
# a message naming the file/line/column, nothing written.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_plot.sh      (about 45 s)
set -euo pipefail

NAME=test_tauq_plot
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scen=$root/host/scenarios

# Non-blank: grey-level variance > 1e-3 and > 2 % of pixels not background.
nonblank='
import sys
import matplotlib.image as im
import numpy as np
names = sys.argv[1:]
for path in names:
    img = im.imread(path)[:, :, :3]
    grey = img.mean(axis=2)
    ink = float((np.abs(img - img[0, 0]).max(axis=2) > 0.1).mean())
    var = float(grey.var())
    if not (var > 1e-3 and ink > 0.02):
        sys.exit("%s looks blank: variance %.2e, ink %.3f" % (path, var, ink))
print("%d figures, each with grey variance > 1e-3 and > 2 %% ink" % len(names))'

# The checker can fail: a white image and a flat grey one are rejected.
/usr/bin/python3 -c '
import sys, numpy as np, matplotlib.image as im
im.imsave(sys.argv[1], np.ones((50, 80, 3)))
im.imsave(sys.argv[2], np.full((50, 80, 3), 0.5))' "$tmp/white.png" "$tmp/grey.png"
for blank in white grey; do
    if "$py" - "$tmp/$blank.png" <<<"$nonblank" >/dev/null 2>&1; then
        fail "pixel check rejects a $blank image"
    else
        pass "pixel check rejects a $blank image"
    fi
done

single=(joint_positions joint_velocities ee_position ee_velocity ee_speed ee_path_3d joint_torques error_norm)
# rrr3_js_full without -o: the default DIR/figures.
for spec in rrr3_js_full:0.6 omni3_traj_pid_ff:0.5 iiwa14_os_circle_cubic:1 omni3_impedance_under:0.5 \
    planar2_task_jt:0.5; do
    name=${spec%%:*}
    short_run "$name" "${spec#*:}" || continue
    figs=$tmp/figs/$name
    args=(-o "$figs")
    if [ "$name" = rrr3_js_full ]; then figs=$tmp/runs/$name/figures args=(); fi
    if expect_ok "plot $name" plot "$tmp/runs/$name" "${args[@]}"; then
        files=()
        missing=""
        for f in "${single[@]}"; do
            [ -s "$figs/$f.png" ] || missing+=" $f"
            files+=("$figs/$f.png")
        done
        if [ -n "$missing" ] || [ "$(wc -l <"$tmp/out")" -ne ${#single[@]} ]; then
            fail "plot $name: missing figures:$missing" "$(cat "$tmp/out")"
        else
            check_py "plot $name: not blank" "$nonblank" "${files[@]}"
        fi
    fi
done

# The overlay of three controllers (seed 001 figs. 24-26).
short_run rrr3_js_gravity 0.6 && short_run rrr3_js_decentral 0.6
compare=(compare_joint_positions compare_joint_velocities compare_joint_torques compare_ee_position compare_ee_speed
    compare_ee_path_3d compare_error_norm)
if expect_ok "plot overlay" plot "$tmp/runs/rrr3_js_full" "$tmp/runs/rrr3_js_gravity" "$tmp/runs/rrr3_js_decentral" \
    -o "$tmp/figs/compare"; then
    files=()
    for f in "${compare[@]}"; do files+=("$tmp/figs/compare/$f.png"); done
    check_py "overlay of 3 runs: ${#compare[@]} compare_*.png, not blank" "$nonblank" "${files[@]}"
fi
if ls -a "$tmp/figs" "$tmp/runs" | grep -q '\.tmp'; then fail "scratch directories left behind"; else pass "no scratch directories left"; fi

# tauq report on a hand-made suite output: two runs, one errored entry, one comparison group.
rep=$tmp/report_out
mkdir -p "$rep"
cp -r "$tmp/runs/rrr3_js_full" "$tmp/runs/rrr3_js_gravity" "$rep/"
rm -rf "$rep/rrr3_js_full/figures"
"$py" -c '
import json, sys
row = lambda n, c, o: {"name": n, "robot": "rrr3", "controller": c, "scalar": "fixed", "outcome": o,
                       "error": None if o != "error" else "timed out", "rms_joint_error_rad": [0.1, 0.2],
                       "max_ee_error_m": 0.5, "settling_time_s": None, "peak_torque_nm": [10, -20], "failures": []}
json.dump({"dir": "host/scenarios", "passed": 2, "failed": 0, "errors": 1,
           "scenarios": [row("rrr3_js_full", "computed_torque/full", "pass"),
                         row("rrr3_js_gravity", "computed_torque/gravity", "pass"),
                         row("rrr3_js_lost", "computed_torque/full", "error")]}, open(sys.argv[1], "w"))' "$rep/summary.json"
printf '# test\njs | full vs gravity | rrr3_js_full rrr3_js_gravity rrr3_js_lost\n' >"$tmp/comparisons.txt"
if expect_ok "report" report "$rep" --comparisons "$tmp/comparisons.txt"; then
    check_py "report: every linked figure and replay exists, the errored run is listed" '
import os, re, sys
out = sys.argv[1]
html = open(os.path.join(out, "report.html")).read()
imgs = re.findall(r"<img src=\"([^\"]+)\"", html)
links = re.findall(r"<a href=\"([^\"#]+)\"", html)
missing = [p for p in imgs + links if not os.path.isfile(os.path.join(out, p))]
assert not missing, missing
assert len([i for i in imgs if i.startswith("compare/js/")]) == 7, imgs
assert len([i for i in imgs if "/figures/" in i]) == 16, len(imgs)
assert sum(1 for l in links if l.endswith("replay.html")) >= 2
assert "rrr3_js_lost" in html and "no figures" in html and "timed out" in html
assert not [n for n in os.listdir(out) if ".tmp" in n]
print("%d figures and %d links, all present; the errored run listed with its reason" % (len(imgs), len(links)))' "$rep"
fi
expect_error "report without summary.json" "summary.json: missing" report "$tmp/runs"

# Bad input: exit 2, message, nothing written.
good=$tmp/runs/rrr3_js_full
bad() {  # bad NAME SETUP_DIR: a copy of the good run to spoil
    rm -rf "$tmp/bad/$1"
    mkdir -p "$tmp/bad"
    cp -r "$good" "$tmp/bad/$1"
    rm -rf "$tmp/bad/$1/figures"
}
nothing_written() {  # nothing_written NAME DIR: no figure directory, no scratch
    if [ -e "$2" ] || ls -a "$(dirname "$2")" | grep -q '\.tmp-'; then fail "$1: something was written"; else pass "$1: nothing written"; fi
}
expect_error "missing directory" "no-such-run: no such directory" plot "$tmp/no-such-run" -o "$tmp/o1"
nothing_written "missing directory" "$tmp/o1"

bad nolog && rm "$tmp/bad/nolog/log.csv"
expect_error "missing log.csv" "nolog/log.csv: missing" plot "$tmp/bad/nolog"
nothing_written "missing log.csv" "$tmp/bad/nolog/figures"

bad nocol && "$py" -c '
import sys
p = sys.argv[1]
rows = [l.rstrip("\n").split(",") for l in open(p)]
i = rows[0].index("qd2")
open(p, "w").write("".join(",".join(r[:i] + r[i + 1:]) + "\n" for r in rows))' "$tmp/bad/nocol/log.csv"
expect_error "missing column" "log.csv:1: column 'qd2': missing" plot "$tmp/bad/nocol"
nothing_written "missing column" "$tmp/bad/nocol/figures"

bad empty && head -1 "$good/log.csv" >"$tmp/bad/empty/log.csv"
expect_error "empty log (header only)" "log.csv: 0 records.*empty" plot "$tmp/bad/empty"
nothing_written "empty log" "$tmp/bad/empty/figures"
bad zero && : >"$tmp/bad/zero/log.csv"
expect_error "empty log (0 bytes)" "log.csv: empty" plot "$tmp/bad/zero"

bad number && sed -i '5s/^\([^,]*\),[^,]*,/\1,abc,/' "$tmp/bad/number/log.csv"
expect_error "bad number" "log.csv:5: column 'q1': 'abc' is not a number" plot "$tmp/bad/number"
nothing_written "bad number" "$tmp/bad/number/figures"

bad short_row && sed -i '7s/,[^,]*$//' "$tmp/bad/short_row/log.csv"
expect_error "row with a missing field" "log.csv:7: [0-9]+ fields, the header has" plot "$tmp/bad/short_row"

bad nometa && "$py" -c '
import json, sys
m = json.load(open(sys.argv[1])); del m["controller"]; json.dump(m, open(sys.argv[1], "w"))' "$tmp/bad/nometa/metrics.json"
expect_error "metrics.json without controller" "metrics.json: field 'controller': missing" plot "$tmp/bad/nometa"

expect_error "several DIRs without -o" "-o FIGDIR is required" plot "$good" "$tmp/runs/rrr3_js_gravity"
expect_error "overlay of different robots" "different robots.*3 joints.*7" plot "$good" "$tmp/runs/iiwa14_os_circle_cubic" -o "$tmp/o2"
nothing_written "overlay of different robots" "$tmp/o2"
expect_error "no interpreter" "/no/python3 not found" plot "$good" -o "$tmp/o3" --python /no/python3
nothing_written "no interpreter" "$tmp/o3"

finish
