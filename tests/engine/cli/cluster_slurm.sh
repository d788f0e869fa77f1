#!/usr/bin/env bash
# A real Slurm on this machine: munged, slurmctld and slurmd started as a one-node cluster
# whose configuration, state, spool and logs live in the test's folder (the munge socket in a
# short folder of /tmp), as root, as in the project's container; the job array of
# scripts/cluster/swath-array.sbatch runs the 8 parts of `swath plan`'s dem2image job, a second
# array (afterok) their mosaic, and the mosaic must equal the single run band checksum for band checksum and value for value. The
# daemons are always stopped, by their own pid files, whatever happens.
#
# Where Slurm cannot start here (not root, a package missing, a daemon that will not come up)
# the test exits 77, which ctest reports as skipped, after one line saying exactly why.
#
# usage: cluster_slurm.sh SWATH WORKDIR REPO
set -euo pipefail
swath=$1
work=$2
repo=$3
# shellcheck source=cluster_common.sh
source "$(dirname "$0")/cluster_common.sh"
skip() {
  echo "SKIP: Slurm cannot run here: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "the one-node cluster runs its daemons as root (SlurmUser=root), and this is uid $(id -u)"
for program in munged munge slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$program" >/dev/null || skip "$program is not installed (scripts/setup installs slurm-wlm and munge)"
done

# Daemons of an earlier, killed run of this test: stopped by their pid files before the folder goes.
stop_daemons() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$work/$name.pid" ] || continue
    pid=$(cat "$work/$name.pid" 2>/dev/null) || continue
    [ -n "$pid" ] && kill "$pid" 2>/dev/null || true
  done
  for name in slurmd slurmctld munged; do
    [ -f "$work/$name.pid" ] || continue
    pid=$(cat "$work/$name.pid" 2>/dev/null) || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$work/$name.pid"
  done
  [ -f "$work/socket_dir" ] && rm -rf "$(cat "$work/socket_dir")"
  return 0
}
[ -d "$work" ] && stop_daemons
rm -rf "$work"
mkdir -p "$work/out" "$work/state" "$work/spool" "$work/logs"
trap stop_daemons EXIT

host=$(hostname -s)
# The munge socket in a short folder of its own: a Unix socket's path has at most 107 bytes,
# and a build folder's may be longer.
sockets=$(mktemp -d /tmp/swath-slurm.XXXXXX)
echo "$sockets" >"$work/socket_dir"
# Ports of this run only, away from a system Slurm's 6817/6818.
port=$((20000 + $$ % 20000))
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$work/munge.key"
munged --force --socket="$sockets/munge.socket" --key-file="$work/munge.key" \
  --log-file="$work/munged.log" --pid-file="$work/munged.pid" --seed-file="$work/munged.seed" ||
  skip "munged did not start: $(tail -n 2 "$work/munged.log" 2>/dev/null)"
munge --socket="$sockets/munge.socket" -n >/dev/null </dev/null || skip "munge cannot encode a credential through $sockets/munge.socket"

cat >"$work/slurm.conf" <<CONF
ClusterName=swathtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sockets/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
KillWait=5
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=swath Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -n 3 "$work/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" -N "$host" || skip "slurmd did not start: $(tail -n 3 "$work/slurmd.log" 2>/dev/null)"
deadline=$(($(date +%s) + 60))
until [ "$(sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ]; do
  [ "$(date +%s)" -lt "$deadline" ] || skip "node $host never became idle in 60 s (sinfo: $(sinfo -h -o '%t %E' 2>&1 | head -1); slurmd: $(grep -i error "$work/slurmd.log" | grep -v pmix | tail -n 1))"
  sleep 0.5
done
echo "one-node Slurm up: $(sinfo -h -o '%P %D %t %c CPUs')"

make_scene "$swath" "$work"
"$swath" dem2image "$work/scene/linescan.json" "$work/dem.tif" "$work/lut.tif" "${blocks[@]}" --threads 2 -q
printf 'command,isd,dem,image,out,tiles,co\ndem2image,scene/linescan.json,dem.tif,,out/lut.tif,8,BLOCKXSIZE=1024 BLOCKYSIZE=64\n' >"$work/jobs.csv"
"$swath" plan "$work/jobs.csv" >"$work/parts.txt"
"$swath" plan "$work/jobs.csv" --mosaics >"$work/mosaics.txt"

array=$repo/scripts/cluster/swath-array.sbatch
parts=$(sbatch --parsable --array=0-$(($(wc -l <"$work/parts.txt") - 1)) --cpus-per-task=1 \
  --chdir="$work" --output="$work/logs/part-%a.log" "$array" "$work/parts.txt")
mosaic=$(sbatch --parsable --dependency=afterok:"$parts" --array=0-0 --cpus-per-task=1 \
  --chdir="$work" --output="$work/logs/mosaic-%a.log" "$array" "$work/mosaics.txt")
echo "submitted array $parts (8 parts) and $mosaic (mosaic, afterok)"
deadline=$(($(date +%s) + 180))
while [ -n "$(squeue -h -j "$parts,$mosaic" -o %i 2>/dev/null)" ]; do
  if [ "$(date +%s)" -ge "$deadline" ]; then
    fail "the arrays were not done in 180 s: $(squeue -h -o '%i %t %R' | head -3)"
    break
  fi
  sleep 1
done
for k in $(seq 0 7); do
  grep -q "swath-array: task $k of job $parts" "$work/logs/part-$k.log" 2>/dev/null || fail "task $k did not run (log: $(tail -n 2 "$work/logs/part-$k.log" 2>/dev/null))"
  grep -q -- "--threads 1$" "$work/logs/part-$k.log" || fail "task $k did not take --threads from SLURM_CPUS_PER_TASK"
done
grep -q "mosaic: 8 parts" "$work/logs/mosaic-0.log" 2>/dev/null || fail "the mosaic task did not run: $(tail -n 2 "$work/logs/mosaic-0.log" 2>/dev/null)"
if [ -f "$work/out/lut.vrt" ]; then
  check_mosaic "dem2image on Slurm" "$work/lut.tif" "$work/out/lut.vrt" "$work"/out/lut.part-*.tif
else
  fail "no mosaic $work/out/lut.vrt"
fi

[ "$failures" -eq 0 ] && echo "PASS" || { echo "$failures failure(s)"; exit 1; }
