#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Test slurm_sweep (label cluster): the sweep of docs/sweeps.md as a Slurm job array, for real.
# Starts a one-node Slurm from Debian's packages (munged, slurmctld -D, slurmd -D in the
# foreground: no systemd needed; proctrack/linuxproc, task/none) with a generated slurm.conf on
# localhost and a munge key made for the test, everything in one scratch folder; submits
# examples/slurm/submit.sh (sbatch --array=1-4 with sweep --shard, then the merge as a job with
# --dependency=afterok), waits for it and checks that the merged table equals the unsharded
# sweep in every column but sim_seconds. The services are stopped whatever happens (trap).
# When this machine cannot run Slurm the test fails saying why — it never skips.
#   test_slurm_sweep.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2")
cli=$build/app/posturelab-cli
python=/usr/bin/python3

fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in munged slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$tool" >/dev/null ||
    fail "$tool is not installed (apt-get install munge slurmctld slurmd slurm-client; packaging/install-deps.sh)"
done
[ -x "$cli" ] || fail "posturelab-cli not built at $cli"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/posturelab-slurm.XXXXXX")
chmod 700 "$scratch"
pids=()
show_logs() {
  for log in "$scratch"/log/*.log; do
    [ -s "$log" ] && { echo "--- $(basename "$log") (last 30 lines)"; tail -n 30 "$log"; }
  done >&2
}
stop_services() {
  local status=$?
  [ "$status" -ne 0 ] && show_logs
  # the daemons this test started, by their PIDs: slurmd, slurmctld, then munged
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$scratch"
  exit "$status"
}
trap stop_services EXIT
trap 'exit 130' INT TERM

mkdir -p "$scratch"/{munge,log,state,spool,work}
chmod 700 "$scratch/munge"
# munge: a key of this test only, its own socket; munged refuses a key anyone else can read
dd if=/dev/urandom of="$scratch/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$scratch/munge/munge.key"
munged --foreground --force --key-file="$scratch/munge/munge.key" --socket="$scratch/munge/munge.socket" \
  --pid-file="$scratch/munge/munged.pid" --seed-file="$scratch/munge/munged.seed" \
  --log-file="$scratch/log/munged.log" >"$scratch/log/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$scratch/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$scratch/munge/munge.socket" ] || fail "munged did not start: $(cat "$scratch"/log/munged*.log)"

# two free TCP ports on localhost for slurmctld and slurmd
read -r ctld_port slurmd_port < <("$python" -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$scratch/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=posturelab-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$scratch/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -i -f "$SLURM_CONF" >"$scratch/log/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$scratch/log/slurmd.out.log" 2>&1 &
pids+=($!)
idle=""
for _ in $(seq 120); do
  for pid in "${pids[@]}"; do
    kill -0 "$pid" 2>/dev/null || fail "a Slurm daemon exited at start (PID $pid): this machine cannot run it, see the logs"
  done
  idle=$(sinfo -h -N -o '%T' 2>/dev/null || true)
  [ "$idle" = idle ] && break
  sleep 0.5
done
[ "$idle" = idle ] || fail "the node did not become idle in 60 s (sinfo: '${idle:-no answer}')"
echo "slurm: one node '$host' idle ($cpus CPUs), slurmctld on port $ctld_port"

# The documented job array, as a user submits it: from a folder holding scenes/, with
# posturelab-cli on PATH.
work=$scratch/work
ln -s "$source/scenes" "$work/scenes"
cp "$source"/examples/slurm/{submit.sh,sweep.sbatch,merge.sbatch} "$work/"
export PATH=$(dirname "$cli"):$PATH
(cd "$work" && ./submit.sh) >"$scratch/log/submit.log" 2>&1 || fail "submit.sh: $(cat "$scratch/log/submit.log")"
read -r array merge < <(sed -n 's/^array job \([0-9]*\) .* merge job \([0-9]*\) .*/\1 \2/p' "$scratch/log/submit.log")
[ -n "${merge:-}" ] || fail "submit.sh printed no job ids: $(cat "$scratch/log/submit.log")"
echo "submitted: $(cat "$scratch/log/submit.log")"
state=""
for _ in $(seq 600); do
  record=$(scontrol show job "$merge" 2>/dev/null || true)
  state=$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<<"$record" | head -n 1)
  case $state in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  grep -q "Reason=DependencyNeverSatisfied" <<<"$record" && { state="PENDING (a shard failed: DependencyNeverSatisfied)"; break; }
  sleep 0.5
done
tasks=$(scontrol show job "$array" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort | uniq -c | tr -s ' ' || true)
echo "array tasks: $tasks; merge job: ${state:-unknown}"
[ "$state" = COMPLETED ] || fail "the merge job ended ${state:-never (300 s)}: $(cat "$work"/sweep/slurm-*.out 2>/dev/null)"
ls "$work"/sweep/sweep-{1,2,3,4}-of-4.csv >/dev/null || fail "not every shard wrote its table: $(ls "$work/sweep")"

# The same sweep unsharded, here: the command of sweep.sbatch without --shard.
sweep_args=$(sed -n '/^posturelab-cli sweep /,/--out/p' "$work/sweep.sbatch" | tr -d '\\\n')
read -ra words <<<"$sweep_args"
args=()
for ((i = 2; i < ${#words[@]}; i++)); do
  case ${words[i]} in --shard) i=$((i + 1)) ;; --out) i=$((i + 1)) ;; *) args+=("${words[i]}") ;; esac
done
(cd "$work" && "$cli" sweep "${args[@]}" --out whole/) >"$scratch/log/whole.log" 2>&1 ||
  fail "the unsharded sweep: $(cat "$scratch/log/whole.log")"
"$python" - "$work/sweep/sweep.csv" "$work/whole/sweep.csv" <<'PY'
import csv, sys
merged, whole = (list(csv.reader(open(path, newline=""))) for path in sys.argv[1:3])
assert merged[0] == whole[0], ("headers differ", merged[0], whole[0])
keep = [c for c, name in enumerate(whole[0]) if name != "sim_seconds"]
assert len(merged) == len(whole) > 1, ("rows", len(merged) - 1, len(whole) - 1)
for r, (a, b) in enumerate(zip(merged[1:], whole[1:])):
    for c in keep:
        assert a[c] == b[c], f"run {r}, column {whole[0][c]}: merged {a[c]!r}, unsharded {b[c]!r}"
print(f"merged table = unsharded sweep: {len(whole) - 1} runs, {len(keep)} columns (all but sim_seconds)")
PY

# The documentation shows exactly these scripts.
"$python" - "$source/docs/sweeps.md" "$source"/examples/slurm/{sweep.sbatch,merge.sbatch,submit.sh} <<'PY'
import sys
doc = open(sys.argv[1]).read()
for path in sys.argv[2:]:
    block = "".join("    " + line if line.strip() else line for line in open(path).read().splitlines(True))
    assert block in doc, f"docs/sweeps.md does not show {path} as it is (indented by 4)"
print("docs/sweeps.md shows examples/slurm/{sweep.sbatch,merge.sbatch,submit.sh} as they are")
PY
echo "PASS: the Slurm job array and its merge"
