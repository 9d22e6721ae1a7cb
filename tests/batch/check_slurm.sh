#!/usr/bin/env bash
# Slurm for real (docs/batch.md): a single-node Slurm on this machine (munged,
# slurmctld and slurmd on localhost, started and stopped here), the
# repository's job array scripts/slurm-grade.sbatch over a class in 3 shards,
# `batch merge`, and the merged gradebook must equal an unsharded `batch`.
# Skipped (exit 77) where Slurm is not installed or not as root.
# Usage: check_slurm.sh SHADELAB REPOSITORY_ROOT
set -euo pipefail
shadelab=$1
root=$(cd "$2" && pwd)
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null ||
    { echo "check_slurm: skipped: no $tool here (Debian: apt-get install slurm-wlm munge)"; exit 77; }
done
[[ $(id -u) == 0 ]] || { echo "check_slurm: skipped: the daemons are started as root"; exit 77; }
[[ -d "$root/solutions" ]] || { echo "check_slurm: skipped: no solutions/ for a class to grade"; exit 77; }
tmp=$(mktemp -d)
chmod 755 "$tmp"
fail() { echo "check_slurm: $*" >&2; tail -20 "$tmp"/slurm/*.log >&2 2>/dev/null || true; exit 1; }
stop() {
  for pid_file in "$tmp/slurm/slurmd.pid" "$tmp/slurm/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [[ -s "$pid_file" ]] && kill "$(cat "$pid_file")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$tmp"
}
trap stop EXIT

# A class: the solutions' sources twice (distinct hashes) and the stubs.
for id in alice bob carol; do
  for source in 01_color/color.cpp 02_lighting/lighting.cpp 03_texture/texture.cpp 04_fog/fog.cpp; do
    mkdir -p "$tmp/class/$id/exercises/$(dirname "$source")"
    if [[ $id == carol ]]; then cp "$root/exercises/$source" "$tmp/class/$id/exercises/$source"
    else { echo "// $id"; cat "$root/solutions/$source"; } >"$tmp/class/$id/exercises/$source"; fi
  done
done

# munge: a key of its own, its own socket.
mkdir -p "$tmp/munge" "$tmp/slurm/state" "$tmp/slurm/spool"
chmod 700 "$tmp/munge"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed"
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
export SLURM_CONF="$tmp/slurm/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=shadelabcheck
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/slurm/slurmctld.log
SlurmdLogFile=$tmp/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=check Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -i
slurmd -N localhost
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up"
echo "check_slurm: single-node Slurm up ($(sinfo -h -o '%P %N %T'))"

# The class, unsharded, and the docs' job array in 3 shards, then merged.
# Exercise 01's scenes only (with every unit test): what is under test is the
# job array, its shards and their merge, and the script's options reaching
# batch; grading every scene is Batch.* and gradescope.*'s job (and cost this
# test 2 minutes of CI).
scenes=(--scenes '01_color/*')
"$shadelab" batch "$tmp/class" --out "$tmp/whole" --jobs 2 "${scenes[@]}" >"$tmp/whole.log" 2>&1 ||
  fail "unsharded batch failed"
(cd "$root" && SHADELAB="$shadelab" sbatch --wait --array=1-3 --cpus-per-task=1 --output="$tmp/shard-%a.log" \
  scripts/slurm-grade.sbatch "$tmp/class" "$tmp/sharded" "${scenes[@]}") ||
  { cat "$tmp"/shard-*.log >&2; fail "the job array failed"; }
ls -d "$tmp"/sharded/shard-* >/dev/null || fail "the array wrote no shard"
[[ $(ls -d "$tmp"/sharded/shard-* | wc -l) == 3 ]] || fail "not 3 shards: $(ls "$tmp/sharded")"
"$shadelab" batch merge "$tmp"/sharded/shard-* --out "$tmp/merged" >"$tmp/merge.log" 2>&1 || fail "batch merge failed"
# The script passed its extra options on: only exercise 01's scenes were graded.
python3 - "$tmp/sharded" <<'EOF2' || fail "a shard graded scenes that --scenes left out"
import glob, json, sys
names = [s["id"] for f in glob.glob(sys.argv[1] + "/shard-*/students/*/report/results.json")
         for s in json.load(open(f))["scenes"]]
assert names and all(n.startswith("01_color/") for n in names), sorted(set(names))[:5]
EOF2
# The same rows; hashes and points included.
diff "$tmp/whole/gradebook.csv" "$tmp/merged/gradebook.csv" || fail "the sharded gradebook differs from the unsharded one"
[[ $(grep -c ',graded,' "$tmp/merged/gradebook.csv") == 3 ]] || fail "not every student graded: $(cat "$tmp/merged/gradebook.csv")"
echo "check_slurm: 3 shards on Slurm, merged, equal the unsharded gradebook:"
cat "$tmp/merged/gradebook.csv"
