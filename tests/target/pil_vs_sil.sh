#!/usr/bin/env bash
# Bit-exactness of the control image: runs each scenario with `tauq sil`
# (fixed point, on the host) and `tauq pil` (the Cortex-M3 image in QEMU) and
# requires the tau_raw columns of the two log.csv files to be identical on
# every tick PIL ran, and, for whole runs of the same scenario, the two
# link.json files (what the link faults did, what the firmware counted in
# its STATUS report) identical: a link fault latches on the same tick and
# leaves the same counts in SIL and PIL. Exit 0 if all match, 1 if one
# differs or a run failed.
#
#   pil_vs_sil.sh [--board B] [--duration S] [--out DIR] [--without-faults] [--pil-from DIR] SCENARIO.yaml...
#
# --board B: the board's image (tauq pil --board; default mps2-an385).
# --duration S: PIL runs only the first S seconds (SIL runs the whole scenario
# and the comparison covers PIL's ticks; link.json is not compared).
# --without-faults: SIL runs the scenario with its faults: section removed
# (for link faults a firmware must ride through without a trace, e.g.
# duplicated frames; link.json is not compared). --pil-from DIR: the PIL run
# of each scenario is DIR/<name>/ (already made), not run again.
# Environment: TAUQ (the tauq binary).
set -uo pipefail

tauq=${TAUQ:-build/host/bin/tauq}
duration=()
board=(--board mps2-an385)
out=""
without_faults=0
pil_from=""
while [[ $# -gt 0 ]]; do
    case $1 in
        --board) board=(--board "$2"); shift 2 ;;
        --duration) duration=(--duration "$2"); shift 2 ;;
        --out) out=$2; shift 2 ;;
        --without-faults) without_faults=1; shift ;;
        --pil-from) pil_from=$2; shift 2 ;;
        -*) echo "pil_vs_sil.sh: unknown option $1" >&2; exit 2 ;;
        *) break ;;
    esac
done
[[ $# -ge 1 ]] || { echo "usage: pil_vs_sil.sh [--board B] [--duration S] [--out DIR] [--without-faults] [--pil-from DIR] SCENARIO.yaml..." >&2; exit 2; }
[[ -x $tauq ]] || { echo "pil_vs_sil.sh: no tauq at $tauq" >&2; exit 2; }
mkdir -p "${out:-.}" || exit 2
if [[ -z $out ]]; then
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
fi

# Prints "ticks compared" or the first differing tick; exit 1 on a difference.
compare() {
    awk -F, '
        FNR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^tau_raw[0-9]+$/) col[FILENAME, ++ncol[FILENAME]] = i; next }
        FILENAME == ARGV[1] { for (j = 1; j <= ncol[FILENAME]; ++j) sil[FNR, j] = $(col[FILENAME, j]); nsil = FNR; next }
        {
            if (ncol[FILENAME] != ncol[ARGV[1]]) { print "different joint counts"; bad = 1; exit }
            if (FNR > nsil) { print "PIL has more ticks than SIL"; bad = 1; exit }
            for (j = 1; j <= ncol[FILENAME]; ++j)
                if ($(col[FILENAME, j]) != sil[FNR, j]) {
                    printf "tick %d (t = %s s) joint %d: SIL tau_raw %s, PIL %s\n", FNR - 2, $1, j, sil[FNR, j], $(col[FILENAME, j])
                    bad = 1; exit
                }
            n = FNR - 1
        }
        END { if (!bad) printf "%d ticks identical\n", n; exit bad }
    ' "$1" "$2"
}

failed=0
for scenario in "$@"; do
    name=$(basename "$scenario" .yaml)
    sil_scenario=$scenario
    if [[ $without_faults == 1 ]]; then
        sil_scenario=$out/$name.without-faults.yaml  # (a built-in robot: no relative paths to keep)
        awk '/^faults:/ { skip = 1; next } skip && /^[^ #-]/ { skip = 0 } !skip' "$scenario" >"$sil_scenario"
    fi
    "$tauq" sil "$sil_scenario" --scalar fixed -o "$out/$name/sil" >"$out/$name.sil.txt" 2>&1
    rc=$?
    if [[ $rc -ge 2 ]]; then
        echo "FAIL $name: tauq sil exited $rc"; sed 's/^/    /' "$out/$name.sil.txt"; failed=1; continue
    fi
    pil=$out/$name/pil
    if [[ -n $pil_from ]]; then
        pil=$pil_from/$name
        [[ -f $pil/log.csv ]] || { echo "FAIL $name: no PIL run in $pil"; failed=1; continue; }
    else
        "$tauq" pil "$scenario" "${board[@]}" "${duration[@]}" -o "$pil" >"$out/$name.pil.txt" 2>&1
        rc=$?
        if [[ $rc -ge 2 ]]; then
            echo "FAIL $name: tauq pil exited $rc"; sed 's/^/    /' "$out/$name.pil.txt"; failed=1; continue
        fi
    fi
    if ! result=$(compare "$out/$name/sil/log.csv" "$pil/log.csv"); then
        echo "FAIL $name: $result"; failed=1; continue
    fi
    if [[ ${#duration[@]} -eq 0 && $without_faults == 0 ]]; then
        if ! cmp -s "$out/$name/sil/link.json" "$pil/link.json"; then
            echo "FAIL $name: $result, but link.json differs:"; diff "$out/$name/sil/link.json" "$pil/link.json" | sed 's/^/    /'
            failed=1; continue
        fi
        result="$result, link counters identical"
    fi
    echo "ok   $name: $result"
done
exit $failed
