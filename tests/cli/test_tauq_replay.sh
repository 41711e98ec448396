#!/usr/bin/env bash
# Tests of `tauq replay` (host/cli/replay_command.cpp, host/report/replay_page.cpp,
# host/report/link_points.cpp, host/report/replay_template.html) on short SIL
# runs of a 3-joint and a 7-joint arm:
#  - the page is self-contained (no http(s) URL, no external script, style or font);
#  - its frames agree with independent numbers: the FK end effector equals the
#    EE position the firmware logged (fixed point, 1 mm), link lengths stay
#    constant (rigid links; 3e-5 m, the page's 6 significant digits), the base
#    is at the origin, frame times are log times;
#  - headless Chromium opens it, the page reports "ready" in the DOM and logs no
#    console error; a deliberately broken page reports "error" (the check can fail);
#  - a screenshot shows the arm drawn (pixels of the arm's colour on the canvas);
#  - bad input (missing directory, empty log, unknown robot, missing output
#    directory, a robot of another DOF): exit 2, a message, no page written.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_replay.sh      (about 30 s)
set -euo pipefail

NAME=test_tauq_replay
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scen=$root/host/scenarios
chromium=${CHROMIUM:-chromium}
if ! command -v "$chromium" >/dev/null 2>&1; then
    echo "$NAME: $chromium not found (Debian package chromium: make deps)" >&2
    exit 1
fi

# browser ARGS... URL: headless Chromium (no network), console messages on stderr.
browser() {
    set +e
    timeout 60 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
        --user-data-dir="$tmp/chromium-profile" --enable-logging=stderr --v=0 "$@" >"$tmp/dom" 2>"$tmp/console"
    brc=$?
    set -e
}

short_run rrr3_os_a 0.8
short_run iiwa14_os_circle_cubic 1.5

for name in rrr3_os_a iiwa14_os_circle_cubic; do
    page=$tmp/runs/$name/replay.html
    if expect_ok "replay $name" replay "$tmp/runs/$name"; then
        [ "$(cat "$tmp/out")" = "$page" ] && [ -s "$page" ] && pass "replay $name: wrote DIR/replay.html" ||
            fail "replay $name: page" "$(cat "$tmp/out")"
    fi
done

page=$tmp/runs/iiwa14_os_circle_cubic/replay.html
if grep -Eqi '(https?:)?//[a-z0-9.-]+\.[a-z]{2,}/|<script[^>]+src=|<link[^>]+href=|@import|@font-face|url\(' "$page"; then
    fail "self-contained: the page references something outside itself" "$(grep -Eoi '(https?:)?//[a-z0-9./-]+|<script[^>]+src=[^>]*>|<link[^>]*>|url\([^)]*\)' "$page" | head)"
else
    pass "self-contained: no URL, external script, stylesheet or font"
fi

check_py "frames vs the log (FK end effector = logged x within 1 mm, rigid links, base at origin)" '
import csv, json, math, re, sys
worst_ee = worst_len = 0.0
for page, log in zip(sys.argv[1::2], sys.argv[2::2]):
    d = json.loads(re.search(r"<script id=\"tauq-data\" type=\"application/json\">(.*?)</script>", open(page).read(), re.S).group(1))
    rows = list(csv.DictReader(open(log)))
    n, P = len(d["t"]), d["dof"] + 2
    assert d["records"] == len(rows) and len(d["arm"]) == n * P * 3 and len(d["arm_des"]) == n * P * 3
    assert 2 <= d["dof"] <= 7
    times = {float(r["t"]): r for r in rows}
    lengths = None
    for k in range(n):
        pts = [d["arm"][(k * P + j) * 3:(k * P + j) * 3 + 3] for j in range(P)]
        assert pts[0] == [0, 0, 0], pts[0]
        row = times[d["t"][k]]  # every frame is a log record
        x = [float(row[a]) for a in ("x", "y", "z")]
        worst_ee = max(worst_ee, math.dist(pts[-1], x))
        seg = [math.dist(pts[j], pts[j + 1]) for j in range(P - 1)]
        lengths = lengths or seg
        worst_len = max(worst_len, max(abs(a - b) for a, b in zip(seg, lengths)))
    assert abs(d["t"][-1] - float(rows[-1]["t"])) < 1e-12  # the last record is always a frame
assert worst_ee < 1e-3, worst_ee
assert worst_len < 3e-5, worst_len  # the page keeps 6 significant digits
print("|FK(q) - x| <= %.2e m (bound 1e-3); link length spread %.1e m (bound 3e-5)" % (worst_ee, worst_len))' \
    "$tmp/runs/rrr3_os_a/replay.html" "$tmp/runs/rrr3_os_a/log.csv" "$page" "$tmp/runs/iiwa14_os_circle_cubic/log.csv"

# The page in the browser: status in the DOM, no console error.
console_errors() { grep -E 'CONSOLE.*(Uncaught|Error|error)' "$tmp/console" || true; }
browser --dump-dom "file://$page#t=0.7"
status=$(grep -o '<p id="status"[^>]*>[^<]*' "$tmp/dom" || true)
if [ "$brc" -eq 0 ] && [[ "$status" == *'data-status="ready"'* ]] && [ -z "$(console_errors)" ]; then
    pass "chromium: ${status#*>}; no console error"
else
    fail "chromium: exit $brc, status '$status'" "$(console_errors; tail -5 "$tmp/console")"
fi

# The check can fail: a page with corrupt data must say "error" and log it.
sed 's/"dof":7/"dof":6/' "$page" >"$tmp/broken.html"
browser --dump-dom "file://$tmp/broken.html"
status=$(grep -o '<p id="status"[^>]*>[^<]*' "$tmp/dom" || true)
if [[ "$status" == *'data-status="error"'* ]] && [ -n "$(console_errors)" ]; then
    pass "chromium: a broken page is caught (${status#*>})"
else
    fail "chromium: a broken page went unnoticed: '$status'" "$(tail -5 "$tmp/console")"
fi

# Screenshot: the arm (#1f4e9c) and joint markers (#f0a30a) are on the canvas.
browser --window-size=1000,900 --screenshot="$tmp/shot.png" "file://$page#t=1"
check_py "screenshot shows the arm" '
import sys
import matplotlib.image as im
import numpy as np
img = im.imread(sys.argv[1])[:, :, :3] * 255
def count(rgb):
    return int((np.abs(img - np.array(rgb)).max(axis=2) < 40).sum())
arm, joints = count((31, 78, 156)), count((240, 163, 10))
assert arm > 800 and joints > 50, (arm, joints)
grey = img.mean(axis=2)
assert grey.var() > 50, grey.var()
print("%d arm pixels (> 800), %d joint-marker pixels (> 50)" % (arm, joints))' "$tmp/shot.png"

# Bad input.
good=$tmp/runs/rrr3_os_a
expect_error "missing directory" "nope: no such directory" replay "$tmp/nope"
mkdir -p "$tmp/bad" && cp -r "$good" "$tmp/bad/empty" && rm -f "$tmp/bad/empty/replay.html" &&
    head -1 "$good/log.csv" >"$tmp/bad/empty/log.csv"
expect_error "empty log" "log.csv: 0 records.*empty" replay "$tmp/bad/empty"
[ ! -e "$tmp/bad/empty/replay.html" ] && pass "empty log: no page written" || fail "empty log: a page was written"
expect_error "unknown robot" "unknown robot 'nobot'" replay "$good" --robot nobot -o "$tmp/x.html"
expect_error "robot of another DOF" "3 joints, robot 'iiwa14' has 7" replay "$good" --robot iiwa14 -o "$tmp/x.html"
expect_error "missing output directory" "no directory" replay "$good" -o "$tmp/no/dir/x.html"
[ ! -e "$tmp/x.html" ] && pass "bad input: no page written" || fail "bad input: a page was written"

finish
