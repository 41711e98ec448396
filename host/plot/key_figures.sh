#!/usr/bin/env bash
# The key figures of docs/ from the SIL runs of `make run`:
#   host/plot/key_figures.sh TAUQ OUT DEST      (make figures: TAUQ build/host/bin/tauq, OUT out, DEST docs/figures)
# Each figure is `tauq plot` of runs in OUT, copied to DEST/<name>.png; docs/plots.md lists what each shows.
# All are made in a scratch directory first: DEST changes only when every one was made.
set -euo pipefail
tauq=${1:?usage: key_figures.sh TAUQ OUT DEST}
out=${2:?usage: key_figures.sh TAUQ OUT DEST}
dest=${3:?usage: key_figures.sh TAUQ OUT DEST}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# plot SET RUN...: tauq plot of OUT/RUN... into $tmp/SET
plot() {
    local set=$1
    shift
    local dirs=()
    for r in "$@"; do dirs+=("$out/$r"); done
    "$tauq" plot "${dirs[@]}" -o "$tmp/$set" >/dev/null
}
# take SET FIGURE NAME: $tmp/SET/FIGURE.png becomes NAME.png
take() { cp "$tmp/$1/$2.png" "$tmp/$3.png" && echo "$dest/$3.png"; }

plot seed001_js rrr3_js_full rrr3_js_gravity rrr3_js_decentral
take seed001_js compare_joint_positions seed001_js_joint_positions
take seed001_js compare_ee_speed seed001_js_ee_speed
plot seed001_os rrr3_os_a rrr3_os_b rrr3_os_vlimit
take seed001_os compare_ee_speed seed001_os_ee_speed
plot seed001_os_a rrr3_os_a
take seed001_os_a ee_path_3d seed001_os_a_ee_path
plot seed003_setpoint planar2_p_setpoint planar2_pd_setpoint planar2_pid_setpoint planar2_pdg_setpoint planar2_ct_setpoint
take seed003_setpoint compare_joint_positions seed003_setpoint_joint_positions
plot seed003_tracking planar2_p_tracking planar2_pd_tracking planar2_pid_tracking planar2_pdg_tracking planar2_ct_tracking
take seed003_tracking compare_joint_positions seed003_tracking_joint_positions
plot seed002_impedance omni3_impedance_over omni3_impedance_under
take seed002_impedance compare_ee_position seed002_impedance_ee_position
plot seed000_circle iiwa14_js_circle_cubic iiwa14_clik_circle_cubic iiwa14_os_circle_cubic
take seed000_circle compare_error_norm seed000_circle_error_norm
plot seed000_os_circle iiwa14_os_circle_cubic
take seed000_os_circle ee_path_3d seed000_os_circle_ee_path

mkdir -p "$dest"
for f in "$tmp"/*.png; do mv "$f" "$dest/"; done
