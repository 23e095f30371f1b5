#!/usr/bin/env bash
# End-to-end test of the Slurm scale-out (scripts/slurm/): starts a single-node Slurm cluster on
# this machine (munged, slurmctld and slurmd on localhost, everything in a temporary folder),
# submits a small sweep (3 trackers x the rendered smoke suite = 9 jobs) as a 4-task array with
# scripts/slurm/submit.sh, waits for the dependent report job, and checks that the merged
# results score exactly like a local run of the same config.
#
# Opt-in: runs only with RGBDBENCH_TEST_SLURM=1 (it installs Debian's slurm-wlm and munge with
# apt-get when they are missing and starts daemons, so it needs root); otherwise it exits 77,
# which ctest reports as skipped.
#
# Usage: SlurmTest.sh RGBDBENCH_BINARY SOURCE_DIR
set -euo pipefail

if [ "${RGBDBENCH_TEST_SLURM:-0}" != "1" ]; then
  echo "skipped: set RGBDBENCH_TEST_SLURM=1 to run the single-node Slurm test (installs slurm-wlm and munge, needs root)"
  exit 77
fi
[ $# -eq 2 ] || { echo "usage: SlurmTest.sh RGBDBENCH_BINARY SOURCE_DIR" >&2; exit 2; }
rgbdbench=$(realpath "$1")
source_dir=$(realpath "$2")
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "the Slurm test runs daemons as root and munged as the munge user: run it as root"
started=$SECONDS

# --- Debian packages ------------------------------------------------------------------------
"$source_dir/scripts/install-packages.sh" slurmctld slurmd slurm-client munge ||
  fail "apt-get install slurmctld slurmd slurm-client munge failed"

# --- a single-node cluster in a temporary folder --------------------------------------------
tmp=$(mktemp -d /tmp/rgbdbench-slurm.XXXXXX)
chmod 755 "$tmp"  # munged runs as the munge user and must reach its folder inside
export SLURM_CONF=$tmp/etc/slurm.conf

stop_daemon() {  # name pidfile: TERM, wait up to 10 s, then KILL
  local pid
  [ -s "$2" ] || return 0
  pid=$(cat "$2")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.2; done
  echo "$1 (pid $pid) did not stop; killing it" >&2
  kill -9 "$pid" 2>/dev/null || true
}
dump_logs() {
  for log in "$tmp"/log/* "$tmp"/work/slurm-results/slurm/*; do
    [ -f "$log" ] || continue
    echo "----- $log (last 40 lines)" >&2
    tail -n 40 "$log" >&2
  done
}
cleanup() {
  local status=$?
  if [ $status -ne 0 ] && [ $status -ne 77 ]; then dump_logs; fi
  if [ -s "$tmp/run/slurmctld.pid" ]; then scancel --quiet --user=root 2>/dev/null || true; fi
  stop_daemon slurmd "$tmp/run/slurmd.pid"
  stop_daemon slurmctld "$tmp/run/slurmctld.pid"
  stop_daemon munged "$tmp/munge/munged.pid"
  rm -rf "$tmp"
  exit $status
}
trap cleanup EXIT
trap 'exit 143' TERM  # so that a timeout or Ctrl-C still stops the daemons
trap 'exit 130' INT

mkdir -p "$tmp"/{etc,log,run,state,spool,munge,work}
# munged checks that its key belongs to the munge user and is private.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$tmp/munge"
chmod 755 "$tmp/munge"  # clients need to reach the socket; the key itself is private
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
runuser -u munge -- munged --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" \
  || { cat "$tmp/munge/munged.log" >&2 2>/dev/null; fail "munged did not start"; }
munge -n --socket="$socket" | unmunge --socket="$socket" > /dev/null || fail "munge credentials do not round-trip"

free_port() {  # the first port from $1 on that nothing listens on
  local port=$1
  while (exec 3<> "/dev/tcp/127.0.0.1/$port") 2>/dev/null; do port=$((port + 1)); done
  echo "$port"
}
ctld_port=$(free_port 16817)
slurmd_port=$(free_port $((ctld_port + 1)))
host=$(hostname -s)
cat > "$SLURM_CONF" <<EOF
# Single-node cluster for tests/slurm/SlurmTest.sh (generated).
ClusterName=rgbdbench-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=600
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 1
done
[ "$state" = "idle" ] || fail "the node is not idle after 60 s (sinfo says '${state:-nothing}')"
echo "single-node Slurm up in $((SECONDS - started)) s (node $host, $(nproc) CPUs)"

# --- the sweep: 3 trackers x the rendered smoke suite --------------------------------------
work=$tmp/work
cat > "$work/sweep.json" <<'EOF'
{
  "name": "slurm-smoke",
  "description": "Slurm test: three deterministic trackers on the rendered smoke suite.",
  "datasets": [{"name": "smoke", "path": "smoke", "synthesize": {"suite": "smoke", "seed": 1}}],
  "trackers": [
    {"name": "KCF", "plugin": "opencv", "type": "kcf"},
    {"name": "MOSSE", "plugin": "opencv", "type": "mosse"},
    {"name": "TM", "plugin": "example", "type": "template_matcher"}
  ],
  "profiles": ["ptb"],
  "output": "results",
  "jobs": 1
}
EOF
# Submitted from another folder than the config's, as on a cluster's login node.
cd "$tmp"
ids=$(RGBDBENCH=$rgbdbench "$source_dir/scripts/slurm/submit.sh" "$work/sweep.json" \
      "$work/slurm-results" 4) || fail "submit.sh failed"
read -r array_id report_id <<< "$ids"
[[ $array_id =~ ^[0-9]+$ && $report_id =~ ^[0-9]+$ ]] || fail "submit.sh printed '$ids', expected two job ids"

deadline=$((SECONDS + 300))
while [ -n "$(squeue -h -j "$array_id,$report_id" -o %i 2>/dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || { squeue >&2; fail "the sweep did not finish within 300 s"; }
  sleep 1
done
report_state=$(scontrol show job "$report_id" | grep -o 'JobState=[A-Z_]*' | head -n 1)
[ "$report_state" = "JobState=COMPLETED" ] || fail "report job $report_id: $report_state"
for task in 0 1 2 3; do
  scontrol show job "${array_id}_$task" | grep -q 'JobState=COMPLETED' || fail "array task $task did not complete"
done
shard_logs=("$work"/slurm-results/slurm/shard-"${array_id}"_*.out)
[ ${#shard_logs[@]} -eq 4 ] || fail "expected 4 shard logs, found ${#shard_logs[@]}"
[ -f "$work/slurm-results/report/index.html" ] || fail "the report job wrote no report"
echo "sweep done on Slurm in $((SECONDS - started)) s (array $array_id, report $report_id)"

# --- the same config locally, and the comparison -------------------------------------------
"$rgbdbench" run "$work/sweep.json" --out "$work/local-results" > /dev/null 2>&1 \
  || fail "the local run failed"
# Every score of every tracker, overall and per category; fps is timing, not a result.
scores() { "$rgbdbench" eval --results "$1" --json | grep -v '"fps":'; }
same_scores() { diff <(scores "$1") <(scores "$2"); }
same_scores "$work/slurm-results" "$work/local-results" \
  || fail "the Slurm sweep's scores differ from the local run's (diff above)"
[ "$(scores "$work/slurm-results" | grep -cE '"failed_jobs": 0,?$')" -eq 3 ] \
  || fail "the Slurm sweep has failed jobs, or not 3 trackers"

# The comparison must be able to fail: without one job file the scores differ.
cp -r "$work/slurm-results" "$work/incomplete"
rm "$work/incomplete/jobs/MOSSE/smoke/smoke_turn.json"
if same_scores "$work/incomplete" "$work/local-results" > /dev/null; then
  fail "a sweep missing a job scores like the complete local run: the comparison is blind"
fi
echo "PASS: the 4-task Slurm array's merged results score exactly like the local run ($((SECONDS - started)) s in all)"
