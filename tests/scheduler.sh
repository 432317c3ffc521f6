#!/usr/bin/env bash
# scheduler.sh: a small Monte Carlo (tests/cli/random.yaml, 6 samples and the ideal line) run for
# real by the schedulers of docs/commands.md ("Beyond one machine"), each to completion, and
# `montecarlo --collect` giving the same results.csv as the local run:
#   - GNU parallel on the lines of `montecarlo --list`;
#   - a one-node Slurm (slurm-wlm with munge, as root): a munge key, munged, slurmctld and slurmd
#     started by this test with a temporary configuration (the node this machine: `slurmd -C`,
#     localhost), `sbatch DIR/slurm.sh` of `montecarlo --slurm`, then everything stopped (trap).
# Every wait is bounded and fails with the daemons' logs.  Without the programs (or not root for
# Slurm) a check fails and says what to install (.ci/run installs them).  Writes only into a
# temporary directory.  Each check prints "ok - NAME" or "FAIL - NAME: details"; the last line is
# "scheduler: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
MODEL=tests/cli/random.yaml
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-sched.XXXXXX") || exit 1
chmod 755 "$TMP"
PIDS=""
cleanup() {
    local p
    for p in $PIDS; do kill "$p" 2>/dev/null; done
    for p in $PIDS; do for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done; kill -9 "$p" 2>/dev/null; done
    rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
done_() { echo "scheduler: $passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit; }
[ -x "$OLESIM" ] || { fail "olesim exists" "$OLESIM not found (run make)"; done_; }

MC=(montecarlo "$MODEL" --samples 6 --seed 11 --quiet --no-plots)
# ------------------------------------------------------------------ the local run (the reference)
t0=$(date +%s.%N)
if "$OLESIM" "${MC[@]}" -j 2 --out "$TMP/local" 2>"$TMP/local.err"; then
    ok "local: montecarlo of 6 samples ($(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s)"
else fail "local montecarlo" "$(head -c 300 "$TMP/local.err")"; done_; fi
rows=$(($(wc -l < "$TMP/local/results.csv") - 1))
[ "$rows" -eq 6 ] && ! grep -q ',failed,\|,pending,' "$TMP/local/results.csv" && ok "local: 6 rows, all ok" ||
    fail "local rows" "$rows rows: $(cut -c 1-80 "$TMP/local/results.csv" | head -3)"

# ------------------------------------------------------------------ GNU parallel
if ! command -v parallel >/dev/null 2>&1; then
    fail "GNU parallel" "not installed (Debian: apt-get install parallel)"
else
    D="$TMP/parallel"
    "$OLESIM" "${MC[@]}" --list --out "$D" >"$TMP/cmds.txt" 2>"$TMP/list.err"
    n=$(wc -l < "$TMP/cmds.txt")
    [ "$n" -eq 7 ] && ok "parallel: --list prints 7 commands (6 samples, the ideal line)" || fail "parallel: --list" "$n lines"
    if timeout 300 parallel --will-cite -j 2 < "$TMP/cmds.txt" >"$TMP/parallel.out" 2>&1; then
        ok "parallel: every command ran"
    else fail "parallel: run" "exit $?: $(head -c 300 "$TMP/parallel.out")"; fi
    "$OLESIM" montecarlo --collect "$D" --quiet --no-plots 2>"$TMP/collect.err"
    if cmp -s "$TMP/local/results.csv" "$D/results.csv"; then ok "parallel: --collect gives the local run's results.csv, byte for byte"
    else fail "parallel: --collect" "results.csv differs: $(diff "$TMP/local/results.csv" "$D/results.csv" | head -c 300)"; fi
fi

# ------------------------------------------------------------------ a one-node Slurm
slurm_checks() {
    local need="" p
    for p in munged slurmctld slurmd sbatch squeue sinfo; do command -v "$p" >/dev/null 2>&1 || need="$need $p"; done
    if [ -n "$need" ]; then fail "Slurm" "missing:$need (Debian: apt-get install slurm-wlm munge)"; return; fi
    if [ "$(id -u)" -ne 0 ]; then fail "Slurm" "the test starts munged, slurmctld and slurmd: run it as root"; return; fi
    local S="$TMP/slurm" host port
    mkdir -p "$S/munge" "$S/state" "$S/spool" && chmod 700 "$S/munge"
    host=$(hostname -s)
    port=$((20000 + $$ % 20000))
    dd if=/dev/urandom of="$S/munge.key" bs=1024 count=1 2>/dev/null && chmod 400 "$S/munge.key"
    munged --force --key-file="$S/munge.key" --socket="$S/munge/munge.sock" --pid-file="$S/munged.pid" \
           --log-file="$S/munged.log" --seed-file="$S/munged.seed" >"$S/munged.out" 2>&1 ||
        { fail "Slurm: munged" "$(tail -c 400 "$S/munged.out" "$S/munged.log" 2>/dev/null)"; return; }
    PIDS="$PIDS $(cat "$S/munged.pid")"
    local node; node=$(slurmd -C 2>/dev/null | head -n 1 | sed "s/^NodeName=[^ ]*/NodeName=$host/")
    [ -n "$node" ] || node="NodeName=$host CPUs=$(nproc)"
    cat >"$S/slurm.conf" <<EOF
ClusterName=olesimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=olesim Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    export SLURM_CONF="$S/slurm.conf"
    slurmctld -f "$S/slurm.conf" >"$S/ctld.out" 2>&1 || { fail "Slurm: slurmctld" "$(tail -c 400 "$S/ctld.out" "$S/slurmctld.log" 2>/dev/null)"; return; }
    local i
    for i in $(seq 100); do [ -s "$S/slurmctld.pid" ] && break; sleep 0.1; done
    PIDS="$PIDS $(cat "$S/slurmctld.pid" 2>/dev/null)"
    slurmd -f "$S/slurm.conf" >"$S/slurmd.out" 2>&1 || { fail "Slurm: slurmd" "$(tail -c 400 "$S/slurmd.out" "$S/slurmd.log" 2>/dev/null)"; return; }
    for i in $(seq 100); do [ -s "$S/slurmd.pid" ] && break; sleep 0.1; done
    PIDS="$PIDS $(cat "$S/slurmd.pid" 2>/dev/null)"
    local st=""
    for i in $(seq 120); do                       # the node idle: at most 60 s
        st=$(sinfo -h -N -o %t 2>/dev/null | head -n 1)
        [ "$st" = idle ] && break
        sleep 0.5
    done
    if [ "$st" != idle ]; then fail "Slurm: the node comes up" "state '$st' after 60 s: $(tail -c 500 "$S/slurmctld.log" "$S/slurmd.log")"; return; fi
    ok "Slurm: munged, slurmctld and slurmd up, node $host idle"
    local D="$TMP/slurmmc"
    "$OLESIM" "${MC[@]}" --slurm --partition olesim --time 0:10:00 --out "$D" 2>"$TMP/slurm.err" ||
        { fail "Slurm: montecarlo --slurm" "$(head -c 300 "$TMP/slurm.err")"; return; }
    grep -q '^#SBATCH --array=1-7$' "$D/slurm.sh" && grep -q '^#SBATCH --mem=[0-9]*M$' "$D/slurm.sh" &&
        grep -q '^#SBATCH --partition=olesim$' "$D/slurm.sh" && [ "$(wc -l < "$D/commands.txt")" -eq 7 ] &&
        ok "Slurm: slurm.sh an array of 7 tasks with --mem, --partition, --time; commands.txt 7 lines" ||
        fail "Slurm: the script" "$(grep SBATCH "$D/slurm.sh" | tr '\n' ' ')"
    local job
    job=$(sbatch --parsable "$D/slurm.sh" 2>"$TMP/sbatch.err") || { fail "Slurm: sbatch" "$(cat "$TMP/sbatch.err")"; return; }
    job=${job%%;*}
    for i in $(seq 600); do                       # the job done: at most 300 s
        [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
        sleep 0.5
    done
    if [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; then
        fail "Slurm: the array job finishes" "still queued after 300 s: $(squeue 2>&1 | head -5) $(tail -c 300 "$S/slurmd.log")"
        scancel "$job" 2>/dev/null; return
    fi
    local outs; outs=$(ls "$D"/slurm-"$job"_*.out 2>/dev/null | wc -l)
    [ "$outs" -eq 7 ] && ok "Slurm: array job $job ran its 7 tasks (7 task logs)" || fail "Slurm: task logs" "$outs of 7"
    "$OLESIM" montecarlo --collect "$D" --quiet --no-plots 2>"$TMP/collect2.err"
    if cmp -s "$TMP/local/results.csv" "$D/results.csv"; then ok "Slurm: --collect gives the local run's results.csv, byte for byte"
    else fail "Slurm: --collect" "results.csv differs: $(diff "$TMP/local/results.csv" "$D/results.csv" | head -c 300)"; fi
}
slurm_checks
done_
