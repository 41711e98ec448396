#!/usr/bin/env bash
# Hostile input files through the built tauq: malformed or out-of-range
# scenario YAML (tauq scenario check, tauq sil) and URDF (tauq model) end in
# exit 2, nothing on stdout, nothing written, and a message naming the file:
# FILE:LINE:COL: for every scenario problem (the YAML has positions),
# FILE:LINE: and the link or joint for URDF problems the loader finds (the
# line of the element's tag; urdfdom's own XML errors carry none). One line per check, then
# "N passed, M failed".
#   TAUQ=/path/to/tauq tests/cli/test_tauq_hostile_files.sh
set -euo pipefail

NAME=test_tauq_hostile_files
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
work=$tmp/work
mkdir -p "$work"

# bad_file NAME PATTERN ARGS...: expect_error, and the work directory unchanged.
bad_file() {
    local before
    before=$(ls -laR "$work" | md5sum)
    expect_error "$@"
    if [ "$(ls -laR "$work" | md5sum)" != "$before" ]; then fail "$1: files were written" "$(ls -laR "$work")"; fi
}

base='robot: rrr3
duration_s: 1
initial:
  q: [0, 0, 0]
controller: {kind: pd, kp: 1, kd: 1}
reference: {kind: step, q: [0, 0, 0]}'
y() {  # y NAME CONTENT: writes $tmp/NAME.yaml
    printf '%s\n' "$2" >"$tmp/$1.yaml"
}
y nan "${base/kp: 1/kp: .nan}"
y inf "${base/kd: 1/kd: -.inf}"
y huge "${base/kp: 1/kp: 1e400}"
y negative_gain "${base/kp: 1/kp: -3}"
y gain_count "${base/kp: 1/kp: [1, 2]}"
y zero_duration "${base/duration_s: 1/duration_s: 0}"
y outside_limits "${base/q: \[0, 0, 0\]\}/q: [0, 0, 7]\}}"
y unbalanced "${base/\[0, 0, 0\]\}/[0, 0, 0\}}"
y duplicate "${base}
robot: planar2"
y not_a_map '- 1
- 2'
y rate_zero "${base}
rate_hz: 0"
printf 'robot: rrr3\n\tduration_s: 1\n' >"$tmp/tab.yaml"
head -c 300 /dev/urandom | tr -d '\000' >"$tmp/binary.yaml"
printf '<?xml version="1.0"?>\n<robot name="broken">\n  <link name="a">\n' >"$tmp/broken.urdf"
y robot_broken "${base/robot: rrr3/robot: $tmp/broken.urdf}"

pos() { printf '^%s:[0-9]+:[0-9]+: ' "$tmp/$1.yaml"; }
bad_file "scenario: NaN gain" "$(pos nan)field 'controller.kp'" scenario check "$tmp/nan.yaml"
bad_file "scenario: -inf gain" "$(pos inf)field 'controller.kd'" scenario check "$tmp/inf.yaml"
bad_file "scenario: 1e400 gain" "$(pos huge)field 'controller.kp'" scenario check "$tmp/huge.yaml"
bad_file "scenario: negative gain" "$(pos negative_gain)field 'controller.kp': must be at least 0" scenario check "$tmp/negative_gain.yaml"
bad_file "scenario: gain count" "$(pos gain_count)field 'controller.kp': expected 3 values" scenario check "$tmp/gain_count.yaml"
bad_file "scenario: duration 0" "$(pos zero_duration)field 'duration_s': must be positive" scenario check "$tmp/zero_duration.yaml"
bad_file "scenario: step target outside the joint limits" "$(pos outside_limits)field 'reference.q\[2\]'.*outside its limits" \
    scenario check "$tmp/outside_limits.yaml"
bad_file "scenario: YAML syntax" "$(pos unbalanced)YAML syntax" scenario check "$tmp/unbalanced.yaml"
bad_file "scenario: tab indentation" "$(pos tab)" scenario check "$tmp/tab.yaml"
bad_file "scenario: duplicate key" "$(pos duplicate)field 'robot': duplicate key" scenario check "$tmp/duplicate.yaml"
bad_file "scenario: not a map" "$(pos not_a_map)expected a map" scenario check "$tmp/not_a_map.yaml"
bad_file "scenario: rate 0" "$(pos rate_zero)field 'rate_hz'" scenario check "$tmp/rate_zero.yaml"
bad_file "scenario: binary garbage" "^$tmp/binary.yaml:" scenario check "$tmp/binary.yaml"
bad_file "scenario: its robot's URDF malformed" "broken.urdf" scenario check "$tmp/robot_broken.yaml"
# tauq sil refuses before it runs: no output directory appears.
bad_file "sil: NaN gain, nothing written" "^tauq sil: error: ${tmp}/nan.yaml:[0-9]+:[0-9]+: field 'controller.kp'" sil "$tmp/nan.yaml" -o "$work/out"
bad_file "sil: YAML syntax, nothing written" "^tauq sil: error: ${tmp}/unbalanced.yaml:[0-9]+:[0-9]+: YAML syntax" sil "$tmp/unbalanced.yaml" -o "$work/out"

# URDF: each problem names the file and the element.
urdf=$root/plant/robots/rrr3.urdf
u() {  # u NAME SED_EXPRESSION: $tmp/NAME.urdf from rrr3.urdf
    sed "$2" "$urdf" >"$tmp/$1.urdf"
}
u truncated 's|</robot>||'
u zero_axis '0,/<axis xyz="0 0 1"\/>/s//<axis xyz="0 0 0"\/>/'
u negative_effort '0,/effort="[0-9.]*"/s//effort="-5"/'
u inverted_limits '0,/lower="[^"]*"/s//lower="7"/'
u massless '0,/<mass value="[^"]*"/s//<mass value="0"/'
u unknown_parent '0,/<parent link="[^"]*"/s//<parent link="nowhere"/'
u not_xml 's|<robot|<<robot|'
u loop 's|<parent link="rrr3_link_1"/>|<parent link="rrr3_link_3"/>|'  # joints 2, 3 close a loop off the root
bad_file "URDF: truncated XML" "truncated.urdf: not a valid URDF" model "$tmp/truncated.urdf" --q 0,0,0
bad_file "URDF: not XML" "not_xml.urdf: not a valid URDF" model "$tmp/not_xml.urdf" --q 0,0,0
# urdfdom keeps no positions; the loader finds the element's line in the text.
j1=$(grep -n '<joint name="rrr3_joint_1"' "$urdf" | cut -d: -f1)
l1=$(grep -n '<link name="rrr3_link_1"' "$urdf" | cut -d: -f1)
bad_file "URDF: zero joint axis" "zero_axis.urdf:$j1: joint 'rrr3_joint_1': axis must be a non-zero vector" \
    model "$tmp/zero_axis.urdf" --q 0,0,0
bad_file "URDF: negative effort" "negative_effort.urdf:$j1: joint 'rrr3_joint_1': effort limit must be > 0" \
    model "$tmp/negative_effort.urdf" --q 0,0,0
bad_file "URDF: lower limit above upper" "inverted_limits.urdf:$j1: joint 'rrr3_joint_1': position limits" \
    model "$tmp/inverted_limits.urdf" --q 0,0,0
bad_file "URDF: massless moving link" "massless.urdf:$l1: link 'rrr3_link_1'.*mass" model "$tmp/massless.urdf" --q 0,0,0
bad_file "URDF: kinematic loop apart from the root" "loop.urdf:[0-9]+: link 'rrr3_link_[23]': not connected to the root link" \
    model "$tmp/loop.urdf" --q 0
bad_file "URDF: joint with an unknown parent link" "unknown_parent.urdf" model "$tmp/unknown_parent.urdf" --q 0,0,0

finish
