#!/usr/bin/env bash
# Runs the README's Slurm job array (scripts/sweep_array.sbatch) on a one-node Slurm started
# here from Debian's packages, merges the shards and checks that the merged sweep.csv equals
# the unsharded sweep's, byte for byte. munged, slurmctld and slurmd run as root with all
# their files (key, sockets, config, state, logs) in a temporary folder, on free ports; a
# system munge or Slurm, running or not, is neither used nor disturbed. Everything started
# here is stopped on exit, also on failure or Ctrl-C.
# Usage: slurm_check.sh HANDTRACK_BINARY
set -euo pipefail
bin=$(realpath "$1")
root=$(cd "$(dirname "$0")/.." && pwd)
sbatch_file=$root/scripts/sweep_array.sbatch
shards=4

# The README must show the file that is submitted: the code block after its name.
if ! diff <(awk '/`scripts\/sweep_array.sbatch`/ {f = 1} f && /^```/ {if (b) exit; b = 1; next} b' \
              "$root/README.md") "$sbatch_file"; then
  echo "slurm-check: FAIL: README.md's job array differs from scripts/sweep_array.sbatch"
  exit 1
fi

tmp=$(mktemp -d /tmp/slurm-check.XXXXXX)
chmod 755 "$tmp"  # munged wants its socket's folder searchable by all
pids=()
sbatch_pid=
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "$sbatch_pid" ]; then kill "$sbatch_pid" 2>/dev/null || true; fi
  if [ -f "$tmp/slurmctld.pid" ]; then
    scancel --quiet --user=root 2>/dev/null || true
    for _ in $(seq 20); do  # until the jobs' slurmstepd have ended
      [ -z "$(squeue --noheader 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  # slurmd, slurmctld, munged: in the reverse order of starting.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() {
  echo "slurm-check: FAIL: $*"
  for log in "$tmp"/*.log "$tmp"/work/*.out; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 40 "$log"; }
  done
  exit 1
}

free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# munged: own key, socket, pid, seed and log. setsid: Ctrl-C reaches this script only, so
# that cleanup can still cancel the jobs through the daemons.
mungekey --create --keyfile="$tmp/munge.key"
setsid munged --foreground --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --seed-file="$tmp/munged.seed" \
  > "$tmp/munged.log" 2>&1 &
pids+=($!)

host=$(hostname -s)
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
export SLURM_CONF=$tmp/slurm.conf
cat > "$SLURM_CONF" <<EOF
ClusterName=slurmcheck
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
$(slurmd -C | head -n 1) NodeAddr=127.0.0.1
PartitionName=check Nodes=$host Default=YES MaxTime=10 State=UP
EOF

for _ in $(seq 50); do
  [ -S "$tmp/munge.socket" ] && break
  sleep 0.1
done
[ -S "$tmp/munge.socket" ] || fail "munged did not start"
setsid slurmctld -D -i > "$tmp/slurmctld.log" 2>&1 &
pids+=($!)
setsid slurmd -D > "$tmp/slurmd.log" 2>&1 &
pids+=($!)

start=$SECONDS
until [ "$(sinfo --noheader --nodes="$host" --format=%t 2>/dev/null)" = idle ]; do
  [ $((SECONDS - start)) -lt 60 ] || fail "node $host not idle after 60 s (sinfo: $(sinfo 2>&1 | tr '\n' ' '))"
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || fail "a daemon exited (pid $p)"; done
  sleep 0.5
done
echo "slurm-check: node $host idle after $((SECONDS - start)) s"

# A small synthetic set: 2 sequences of 20 frames.
"$bin" synth --out "$tmp/data" --sequences flexex1,pinch --max-frames 20 > "$tmp/synth.log" 2>&1 ||
  fail "synth failed"

# The job array as the README submits it, but with $shards shards of one core each; it
# runs in $tmp/work, where build/eval/handtrack is this build's binary.
mkdir -p "$tmp/work/build/eval"
ln -s "$bin" "$tmp/work/build/eval/handtrack"
cd "$tmp/work"
start=$SECONDS
sbatch --wait --quiet --array=1-$shards --cpus-per-task=1 "$sbatch_file" "$tmp/data" &
sbatch_pid=$!
wait "$sbatch_pid" || fail "the job array failed"
sbatch_pid=
[ "$(ls -d sweep-* | wc -l)" = $shards ] || fail "not $shards shard folders: $(ls -d sweep-*)"
echo "slurm-check: $shards shards ran in $((SECONDS - start)) s"
build/eval/handtrack merge sweep-* --out sweep > /dev/null

# The same grid unsharded (the job's --param options), in one process.
read -ra params <<< "$(grep -o -- '--param [^ ]*' "$sbatch_file" | tr '\n' ' ')"
"$bin" sweep --data "$tmp/data" --out unsharded "${params[@]}" > unsharded.out 2>&1 ||
  fail "the unsharded sweep failed"

rows=$(($(wc -l < unsharded/sweep.csv) - 1))
if cmp -s sweep/sweep.csv unsharded/sweep.csv; then
  echo "slurm-check: PASS: the merged sweep.csv of $shards shards equals the unsharded one ($rows grid points)"
else
  diff sweep/sweep.csv unsharded/sweep.csv || true
  fail "the merged sweep.csv differs from the unsharded one"
fi
