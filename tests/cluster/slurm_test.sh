#!/usr/bin/env bash
# A real Slurm on this machine: starts munged, slurmctld and slurmd on localhost with a generated
# slurm.conf under a temporary folder, submits a sweep (Monte Carlo draws included) and a
# stability map as 4-task job arrays with scripts/slurm/sweep.sbatch and their merge jobs with
# `sbatch --dependency=afterok` (the sweep through scripts/slurm/submit.sh), waits with a timeout, and compares the merged tables (and the
# map's PNG) byte for byte with the same studies run on one machine. Every daemon it started is
# stopped by the pid in its pid file whatever happens (trap on EXIT).
#
#   slurm_test.sh MVDC_BINARY SOURCE_DIR
#
# Exit status 0: passed; 77 (ctest SKIP_RETURN_CODE): the daemons cannot run here, with the reason;
# anything else: failed.
set -euo pipefail

mvdc=$1
source_dir=$2
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null 2>&1 || skip "'$tool' is not installed (scripts/setup.sh installs slurmd slurmctld slurm-client munge)"
done
((EUID == 0)) || skip "needs root: slurmd runs the jobs as their user and this cluster runs as SlurmUser=root"

tmp=$(mktemp -d /tmp/mvdc-slurm-XXXXXX)
chmod 0700 "$tmp"
stop_daemons() {
  local pidfile pid
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
    [[ -s $pidfile ]] || continue
    pid=$(<"$pidfile")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
cleanup() {
  local status=$?
  stop_daemons
  if ((status != 0 && status != 77)); then
    for log in "$tmp"/*.log "$tmp"/study*/slurm-*.out; do
      [[ -f $log ]] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# munge: a key of 1024 random bytes (0400) in a 0700 folder, its own socket
mkdir -m 0700 "$tmp/munge"
head -c 1024 /dev/urandom > "$tmp/munge/munge.key"
chmod 0400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --key-file="$tmp/munge/munge.key" --socket="$socket" --pid-file="$tmp/munged.pid" \
       --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munge.seed" --force \
  || skip "munged does not start: $(tail -n 1 "$tmp/munged.log" 2>/dev/null)"
for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.1; done
munge -S "$socket" -n | unmunge -S "$socket" | grep -q 'STATUS: *Success' || skip "munge cannot encode and decode a credential"

# slurm.conf: ports of our own (from this shell's pid, so parallel runs do not collide)
host=$(hostname -s)
port=$((20000 + ($$ % 5000) * 2))
conf=$tmp/slurm.conf
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$conf" <<CONF
ClusterName=mvdctest$$
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$conf
slurmctld -f "$conf" || skip "slurmctld does not start: $(tail -n 1 "$tmp/slurmctld.log" 2>/dev/null)"
slurmd -f "$conf" || skip "slurmd does not start: $(tail -n 1 "$tmp/slurmd.log" 2>/dev/null)"
state=
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || skip "the node did not come up idle within 30 s (sinfo: '${state}'; $(tail -n 1 "$tmp/slurmd.log" 2>/dev/null))"
echo "cluster up: $host, ports $port/$((port + 1)), $(nproc) CPUs"

# the two studies, short runs
cd "$source_dir"
sweep_args=(graphs/paper/damping_sweep.yaml --case zeta_3 --param sensors.force.dead_time=0.005,0.01
            --sample 3 --seed 7 --dist 'environment.objects.workpiece.stiffness=loguniform(1e4,1e5)' --set duration=0.4)
map_args=(graphs/paper/paper_scenario.yaml --param controller.nodes.admittance.damping_ratio=2,4
          --delay 0.01:0.02:0.01 --simulate --set duration=0.4)
export MVDC=$mvdc
start=$SECONDS
mkdir -p "$tmp/study_sweep" "$tmp/study_map"
# the sweep through submit.sh, the map by hand
submitted=$(bash scripts/slurm/submit.sh 4 "$tmp/study_sweep" sweep "${sweep_args[@]}")
[[ $submitted =~ ^array\ job\ ([0-9]+)\ \(4\ tasks\),\ merge\ job\ ([0-9]+) ]] || fail "submit.sh printed '$submitted'"
sweep_job=${BASH_REMATCH[1]}
sweep_merge=${BASH_REMATCH[2]}
map_job=$(sbatch --parsable --array=1-4 --output="$tmp/study_map/slurm-%A_%a.out" \
          scripts/slurm/sweep.sbatch "$tmp/study_map" stability-map "${map_args[@]}")
map_merge=$(sbatch --parsable --dependency="afterok:$map_job" --output="$tmp/study_map/slurm-%j-merge.out" \
            scripts/slurm/merge.sbatch "$tmp/study_map")
echo "submitted: sweep array $sweep_job + merge $sweep_merge, map array $map_job + merge $map_merge"

# meanwhile, the same studies on one machine
"$mvdc" sweep "${sweep_args[@]}" --jobs 1 --out "$tmp/single_sweep" > /dev/null
"$mvdc" stability-map "${map_args[@]}" --jobs 1 --out "$tmp/single_map" > /dev/null

deadline=$((SECONDS + 180))
while [[ -n $(squeue -h -j "$sweep_job,$sweep_merge,$map_job,$map_merge" 2>/dev/null) ]]; do
  ((SECONDS < deadline)) || fail "the jobs did not finish within 180 s: $(squeue -h -j "$sweep_job,$sweep_merge,$map_job,$map_merge")"
  sleep 0.5
done
echo "jobs done after $((SECONDS - start)) s"
for job in "$sweep_merge" "$map_merge"; do
  job_state=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z]*')
  [[ $job_state == JobState=COMPLETED ]] || fail "merge job $job: $job_state"
done

# every task wrote its own shard, and the merged tables are the single-machine ones, byte for byte
for study in study_sweep study_map; do
  for k in 1 2 3 4; do
    grep -q "^  shard: $k/4$" "$tmp/$study/shard-$k/shard.yaml" || fail "$study/shard-$k/shard.yaml is not shard $k/4"
  done
done
cmp "$tmp/single_sweep/summary.csv" "$tmp/study_sweep/merged/summary.csv" || fail "merged sweep table differs"
cmp "$tmp/single_sweep/shard.yaml" "$tmp/study_sweep/merged/shard.yaml" || fail "merged sweep shard.yaml differs"
cmp "$tmp/single_map/stability_map.csv" "$tmp/study_map/merged/stability_map.csv" || fail "merged map table differs"
if [[ -f $tmp/single_map/stability_map.png ]]; then
  cmp "$tmp/single_map/stability_map.png" "$tmp/study_map/merged/stability_map.png" || fail "merged map PNG differs"
fi
rows=$(($(wc -l < "$tmp/study_sweep/merged/summary.csv") - 1))
((rows == 6)) || fail "the merged sweep has $rows rows, expected 6"
echo "PASS: 4-task arrays and dependent merges equal the single-machine tables byte for byte"
