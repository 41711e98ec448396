#!/usr/bin/env bash
# `tauq sweep slurm` on a real Slurm: the test starts munged, slurmctld and slurmd on
# localhost (Debian's slurm-wlm 22.05 and munge; a temporary key, slurm.conf with
# proctrack/linuxproc and task/none, private ports and directories), submits a 4-run
# sweep as a job array (--array=0-3%2), waits for it, checks one result and one
# output file per task, and stops the daemons (by their pids) whatever happens.
# If the daemons cannot be started here it says so loudly, with the reason, and
# skips (the script and the $SLURM_ARRAY_TASK_ID path are tested in
# test_tauq_sweep.sh without daemons).
#   TAUQ=/path/to/tauq tests/cli/test_tauq_sweep_slurm.sh
set -euo pipefail

NAME=test_tauq_sweep_slurm
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

skip() {
    printf '\n!!!!!!!! %s: SKIPPED -- Slurm could not be started here: %s\n\n' "$NAME" "$1" >&2
    printf 'SKIPPED %s: %s\n' "$NAME" "$1"
    exit 0
}
for p in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] || skip "$p is not installed (Debian slurm-wlm and munge: make deps)"
done
[ "$(id -u)" = 0 ] || skip "slurmd must run as root to start jobs as their user (uid $(id -u))"

s=$tmp/slurm
mkdir -p "$s/munge" "$s/state" "$s/spool" "$s/log"
chmod 755 "$s" "$s/munge"
dd if=/dev/urandom of="$s/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$s/munge/munge.key"
pids=()
stop_daemons() {
    for f in "$s/slurmd.pid" "$s/slurmctld.pid" "$s/munge/munged.pid"; do
        [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
    done
    sleep 0.5
    rm -rf "$tmp"
}
trap stop_daemons EXIT

/usr/sbin/munged -f --socket="$s/munge/socket" --key-file="$s/munge/munge.key" --log-file="$s/log/munged.log" \
    --pid-file="$s/munge/munged.pid" --seed-file="$s/munge/seed" 2>"$s/log/munged.err" ||
    skip "munged did not start: $(cat "$s/log/munged.err" "$s/log/munged.log" 2>/dev/null | tail -3 | tr '\n' ' ')"

host=$(hostname)
base_port=$((20000 + $$ % 20000))
cat >"$s/slurm.conf" <<CONF
ClusterName=tauqtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base_port
SlurmdPort=$((base_port + 1))
AuthType=auth/munge
AuthInfo=socket=$s/munge/socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$s/state
SlurmdSpoolDir=$s/spool
SlurmctldPidFile=$s/slurmctld.pid
SlurmdPidFile=$s/slurmd.pid
SlurmctldLogFile=$s/log/slurmctld.log
SlurmdLogFile=$s/log/slurmd.log
ReturnToService=2
MpiDefault=none
SchedulerType=sched/builtin
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=tauq Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$s/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF" 2>"$s/log/slurmctld.err" ||
    skip "slurmctld did not start: $(tail -3 "$s/log/slurmctld.err" "$s/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
/usr/sbin/slurmd -f "$SLURM_CONF" 2>"$s/log/slurmd.err" ||
    skip "slurmd did not start: $(tail -3 "$s/log/slurmd.err" "$s/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
idle=""
for _ in $(seq 100); do
    idle=$(sinfo -h -o %t 2>/dev/null || true)
    [ "$idle" = idle ] && break
    sleep 0.1
done
[ "$idle" = idle ] || skip "the node did not come up (sinfo: '$idle'): $(tail -3 "$s/log/slurmctld.log" "$s/log/slurmd.log" | tr '\n' ' ')"
pass "munged, slurmctld and slurmd up on $host (ports $base_port, $((base_port + 1)))"

cp "$root/tests/cli/sweep_short_rrr3.yaml" "$tmp/base.yaml"
cat >"$tmp/s.yaml" <<'YAML'
name: slurmed
base: base.yaml
seed: 5
samples: 4
parameters:
  - path: plant.payload_kg
    uniform: [0, 5]
YAML
expect_ok "plan" sweep plan "$tmp/s.yaml" -o "$tmp/sw" && true
if expect_ok "slurm --submit" sweep slurm "$tmp/sw" --max-running 2 --submit; then
    grep -q "Submitted batch job" "$tmp/out" && pass "submitted: $(tr '\n' ' ' <"$tmp/out")"
fi
for _ in $(seq 600); do
    [ "$(ls "$tmp/sw/results" | grep -c '^[0-9]' || true)" = 4 ] && [ -z "$(squeue -h 2>/dev/null)" ] && break
    sleep 0.1
done
outs=$(ls "$tmp/sw/slurm" | grep -c '_[0-3]\.out$' || true)
if [ "$(ls "$tmp/sw/results" | grep -c '^[0-9]' || true)" = 4 ] && [ "$outs" = 4 ]; then
    pass "the job array ran 4 tasks: 4 results, 4 output files ($(ls "$tmp/sw/slurm" | tr '\n' ' '))"
else
    fail "Slurm array: $(ls "$tmp/sw/results" | tr '\n' ' ') / $(ls "$tmp/sw/slurm" | tr '\n' ' ')" \
        "$(squeue 2>&1; tail -5 "$s/log/slurmctld.log" "$s/log/slurmd.log"; cat "$tmp/sw/slurm/"* 2>/dev/null | head -20)"
fi
grep -h "^run [0-3]:" "$tmp/sw/slurm/"*.out | sort | head -4 >"$tmp/said" || true
[ "$(wc -l <"$tmp/said")" = 4 ] && pass "each task ran its own index (\$SLURM_ARRAY_TASK_ID): $(cut -d, -f1 "$tmp/said" | tr '\n' ' ')" ||
    fail "task outputs" "$(cat "$tmp/sw/slurm/"* 2>/dev/null)"

finish
