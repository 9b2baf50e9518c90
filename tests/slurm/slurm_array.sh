#!/usr/bin/env bash
# A real single-node Slurm (Debian's slurm-wlm with munge) started here, on localhost, from a
# generated munge key and slurm.conf in a temporary folder: a job array of 4 tasks
# (packaging/slurm/sarsnap-array.sbatch) over a 200-job file must do every job exactly once, in
# its shard, with outputs byte-identical to a single-process run; then one task killed mid-run
# and the array resubmitted must finish without redoing any finished job.
# Every daemon it starts is stopped on exit, also on failure. Exits 77 (CTest's SKIP_RETURN_CODE)
# with a message when Slurm cannot start here (not root, packages missing, daemons refuse).
#   tests/slurm/slurm_array.sh SARSNAP_CLI
set -uo pipefail
cli=$(realpath "${1:?usage: slurm_array.sh SARSNAP_CLI}")
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
t0=$SECONDS
log() { echo "[$((SECONDS - t0)) s] $*"; }
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd (job steps as other users)"
for t in munged slurmctld slurmd sbatch squeue scancel scontrol python3; do
  command -v "$t" >/dev/null || skip "$t not installed (packaging/install-deps.sh --test installs slurm-wlm and munge)"
done

T=$(mktemp -d /tmp/sarsnap-slurm.XXXXXX)
chmod 755 "$T"
pids=()
cleanup() {
  local rc=$?
  # scancel first (slurmd would otherwise leave step processes behind), then the daemons we
  # started, by the pids we recorded.
  [ -f "$T/slurm.conf" ] && SLURM_CONF="$T/slurm.conf" timeout 10 scancel --quiet --user=root 2>/dev/null
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for f in slurmctld.log slurmd.log munged.log; do [ -f "$T/$f" ] && { echo "--- $f (tail)"; tail -n 15 "$T/$f"; }; done
  fi
  [ -n "${KEEP_SLURM_TMP:-}" ] && echo "kept $T" || rm -rf "$T"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Ports nobody listens on, so a second run or another Slurm on the machine cannot collide.
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 30000))
    ss -ltn 2>/dev/null | awk '{print $4}' | grep -q ":$p\$" || { echo $p; return; }
  done
}
ctl_port=$(free_port); d_port=$(free_port)
[ "$ctl_port" = "$d_port" ] && d_port=$((ctl_port + 1))
host=$(hostname -s)

# munge: its own key, socket and files, so the machine's munge (if any) is untouched.
mkdir -p "$T/munge" && chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munged.log" --seed-file="$T/munge/munged.seed" \
  >"$T/munged.out" 2>&1 || skip "munged does not start: $(cat "$T/munged.out")"
for _ in $(seq 50); do [ -s "$T/munge/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$T/munge/munged.pid")")

mkdir -p "$T/state" "$T/spool"
cat >"$T/slurm.conf" <<EOF
ClusterName=sarsnaptest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
# Four CPUs declared on any machine, so the 4 tasks run at once (config_overrides: trust this
# file, not the hardware); sarsnap runs them with one thread each.
SlurmdParameters=config_overrides
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=2
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=4 RealMemory=1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld -D -f "$SLURM_CONF" >"$T/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$T/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 150); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then up=1; break; fi
  kill -0 "${pids[1]}" 2>/dev/null || break
  kill -0 "${pids[2]}" 2>/dev/null || break
  sleep 0.2
done
[ $up -eq 1 ] || skip "Slurm did not come up on localhost: $(tail -n 3 "$T/slurmctld.out" "$T/slurmd.out" "$T/slurmctld.log" "$T/slurmd.log" 2>/dev/null | tr '\n' ' ')"
log "slurm: slurmctld :$ctl_port, slurmd :$d_port, node $host up"

# 200 jobs on the default scene at grid 128, each different (centre, scale, seed).
python3 - "$T/jobs.jsonl" <<'EOF'
import sys
with open(sys.argv[1], "w") as f:
    for i in range(200):
        f.write('{"id": "j%03d", "scene": "default", "patch": {"grid": 128, "scaleNmi": %s, "lat": %.4f, "lon": %.4f}, "seed": %d}\n'
                % (i, ("0.65", "1.3", "2.6")[i % 3], 47.03 + 0.003 * (i % 10), -40.05 + 0.003 * (i // 10), i + 1))
EOF

# The reference: the same file in one process, no Slurm.
"$cli" batch "$T/jobs.jsonl" --out "$T/single" --quiet >"$T/single.log" 2>&1 || fail "single-process run: $(cat "$T/single.log")"
log "single process: $(tail -n 1 "$T/single.log")"

# Compares a batch folder with the single-process one: PNG and GeoTIFF bytes, and the JSON
# summaries without their timings (milliseconds differ run to run).
same_as_single() {
  python3 - "$T/single" "$1" <<'EOF'
import json, os, sys
a, b = sys.argv[1], sys.argv[2]
ids = sorted(os.listdir(a))
assert len(ids) == 200, len(ids)
bad = []
for i in ids:
    for f in ("snapshot.png", "snapshot.tif"):
        if open(os.path.join(a, i, f), "rb").read() != open(os.path.join(b, i, f), "rb").read():
            bad.append(i + "/" + f)
    ja, jb = (json.load(open(os.path.join(d, i, "snapshot.json"))) for d in (a, b))
    for j in (ja, jb):
        j.pop("timingsMs", None); j.pop("totalMs", None)
    if ja != jb: bad.append(i + "/snapshot.json")
if bad: sys.exit("differ from the single-process run: " + " ".join(bad[:10]))
EOF
}

# Every job's record is ok, written by the shard it belongs to (index % 4), and each job ran in
# exactly one task (its "done" line in exactly one task log).
check_array() {
  python3 - "$1" "$2" <<'EOF'
import glob, json, os, sys, collections
out, logs = sys.argv[1], sys.argv[2]
recs = [json.load(open(p)) for p in glob.glob(os.path.join(out, "*", "done.json"))]
assert len(recs) == 200, "%d done-records, want 200" % len(recs)
for r in recs:
    assert r["ok"], r
    assert r["shard"] == "%d/4" % (r["index"] % 4), "job %s (index %d) ran in shard %s" % (r["id"], r["index"], r["shard"])
runs = collections.Counter()
for log in glob.glob(os.path.join(logs, "*.log")):
    for line in open(log):
        w = line.split()
        if len(w) >= 2 and w[1] == "done": runs[w[0]] += 1
twice = [i for i, n in runs.items() if n != 1]
assert not twice, "run more than once: %s" % twice[:10]
print("%d jobs ran once each" % sum(runs.values()))
EOF
}

submit() { # OUT LOGDIR: an array of 4 tasks, returns the job id
  sbatch --parsable --array=0-3 --cpus-per-task=1 --chdir="$T" --output="$2/task-%A_%a.log" \
    --export=ALL,SARSNAP_CLI="$cli" "$top/packaging/slurm/sarsnap-array.sbatch" "$T/jobs.jsonl" "$1"
}
wait_idle() { # JOBID: until no task of it is pending or running
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" -o '%i' 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  fail "job $1 still queued after 120 s: $(squeue)"
}

# 1. The array over the whole file.
mkdir -p "$T/logs1"
job=$(submit "$T/array" "$T/logs1") || fail "sbatch refused the array"
wait_idle "$job"
log "array finished"
check_array "$T/array" "$T/logs1" || fail "array run: $(tail -n 5 "$T"/logs1/*.log)"
same_as_single "$T/array" || fail "array outputs"
log "array of 4 tasks: 200 jobs done once each, outputs identical to the single-process run"

# 2. Kill task 1 (shard 1/4) with SIGKILL after it finished a few jobs, then resubmit. Polled
# without forking (a fork costs milliseconds in a sandbox); tried again in a fresh folder if the
# task was too quick to catch.
mkdir -p "$T/logs3"
shard1_files=()
for i in $(seq 1 4 199); do shard1_files+=("j$(printf %03d "$i")/done.json"); done
shard1() { n=0; for f in "${shard1_files[@]}"; do [ -f "$T/resume/$f" ] && n=$((n + 1)); done; }
killed=0
for attempt in 1 2 3; do
  rm -rf "$T/resume" "$T/logs2"; mkdir -p "$T/logs2"
  job=$(submit "$T/resume" "$T/logs2") || fail "sbatch refused the array"
  for _ in $(seq 6000); do
    shard1
    if [ "$n" -ge 2 ]; then
      # SIGKILL the task's sarsnap-cli by the pid its done-records name (at once, as preemption
      # or a node loss would), then let Slurm finish the task off.
      pid=$(sed -n 's/^ *"pid": *\([0-9]*\).*/\1/p' "$T/resume/j001/done.json")
      if [ "$n" -lt 50 ] && kill -9 "$pid" 2>/dev/null; then killed=$n; fi
      scancel --full "${job}_1" 2>/dev/null
      break
    fi
    sleep 0.02
  done
  wait_idle "$job"
  shard1
  [ "$killed" -gt 0 ] && [ "$n" -lt 50 ] && break
  log "attempt $attempt: task 1 finished its 50 jobs before the kill; again"
  killed=0
done
[ "$killed" -gt 0 ] || fail "task 1 could not be killed mid-run in 3 attempts"
before=$(cd "$T/resume" && for f in */done.json; do echo "$f $(md5sum <"$f")"; done)
nbefore=$(echo "$before" | grep -c done.json)
s1=$n
log "task 1 killed after $killed of its 50 jobs ($s1 recorded); $nbefore of 200 done before resubmitting"
job=$(submit "$T/resume" "$T/logs3") || fail "sbatch refused the resubmission"
wait_idle "$job"
after=$(cd "$T/resume" && for f in */done.json; do echo "$f $(md5sum <"$f")"; done)
redone=$(comm -23 <(echo "$before" | sort) <(echo "$after" | sort) | wc -l)
[ "$redone" -eq 0 ] || fail "$redone finished jobs were redone: $(comm -23 <(echo "$before" | sort) <(echo "$after" | sort) | head -3)"
ran=$(cat "$T"/logs3/*.log | awk '$2 == "done"' | wc -l)
skipped=$(cat "$T"/logs3/*.log | awk '$2 == "skipped"' | wc -l)
[ "$ran" -eq $((200 - nbefore)) ] && [ "$skipped" -eq "$nbefore" ] || fail "resubmission ran $ran and skipped $skipped, want $((200 - nbefore)) and $nbefore"
python3 - "$T/resume" <<'EOF' || fail "after the resubmission"
import glob, json, sys
recs = [json.load(open(p)) for p in glob.glob(sys.argv[1] + "/*/done.json")]
assert len(recs) == 200 and all(r["ok"] for r in recs), "%d records" % len(recs)
EOF
same_as_single "$T/resume" || fail "resumed outputs"
"$cli" batch-report "$T/resume" --csv "$T/report.csv" || fail "batch-report"
log "resubmitted: $ran jobs run, $skipped finished ones skipped, none redone; outputs identical"
echo "PASS"
