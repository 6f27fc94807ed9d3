# examples/slurm/grade-course.sbatch on a real, private single-node Slurm:
# munged with its own key and socket, slurmctld and slurmd as this user from a
# generated slurm.conf under $WORK (proctrack/linuxproc, no cgroups), 6
# submissions graded as a 3-task array and merged by the dependent job; the
# merged CSV must equal an unsharded run byte for byte. Every daemon started
# here is stopped on exit. Exit 77 (ctest: skipped) only where Slurm or munge
# is not installed (scripts/setup installs them).
set -euo pipefail
: "${SHEEN:?}" "${SHEEN_SOURCE:?}" "${WORK:?}"
for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (scripts/setup installs slurm-wlm and munge)"; exit 77; }
done
rm -rf "$WORK" && mkdir -p "$WORK"/{munge,spool,state,log} && cd "$WORK"
fail() { echo "FAIL: $*" >&2; for f in log/*.log; do echo "--- $f" >&2; tail -5 "$f" >&2; done; exit 1; }

pids=()
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
trap stop_daemons EXIT

# Ports of our own (two engineers' tests must not meet): from the case's folder.
base=$((20000 + $(cksum <<<"$WORK" | cut -d' ' -f1) % 20000))
host=$(hostname -s)
user=$(id -un)
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 status=none && chmod 400 munge/munge.key
# --force: munged refuses to run as root, or with a socket under a sticky
# world-writable /tmp, without it.
munged --force --foreground --key-file="$WORK/munge/munge.key" --socket="$WORK/munge/munge.sock" \
  --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/log/munged.log" --seed-file="$WORK/munge/seed" &
pids+=($!)
cat >slurm.conf <<CONF
ClusterName=sheen-test
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$WORK/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool/%n
SlurmctldPidFile=$WORK/state/slurmctld.pid
SlurmdPidFile=$WORK/spool/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SlurmdParameters=config_overrides
NodeName=$host CPUs=3 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$WORK/slurm.conf"
for _ in $(seq 50); do [ -S munge/munge.sock ] && break; sleep 0.1; done
[ -S munge/munge.sock ] || fail "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" >log/slurmctld.out 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >log/slurmd.out 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -Eq '^(idle|mix|alloc)' && break
  sleep 0.2
done
sinfo -h -o %t 2>/dev/null | grep -Eq '^(idle|mix|alloc)' || fail "the node did not come up: $(sinfo 2>&1)"

# Six cheap submissions: task 0 renders, task 2 fails to compile in some, the
# rest are missing files (graded at once).
for i in 1 2 3 4 5 6; do
  mkdir -p "subs/student$i"
  cp "$SHEEN_SOURCE"/glsl/torus.vert "$SHEEN_SOURCE"/glsl/00_red.frag "subs/student$i/"
  [ $((i % 2)) -eq 0 ] && echo 'void main() { gl_FragColor = vec4(1.0) }' >"subs/student$i/02_diffuse.frag"
done
SHEEN="$SHEEN" "$SHEEN_SOURCE/examples/slurm/grade-course.sbatch" subs run 3 >submit.out || fail "submit: $(cat submit.out)"
grep -Eq '^array job [0-9]+ \(3 tasks\), merge job [0-9]+' submit.out || fail "submit said: $(cat submit.out)"
for _ in $(seq 300); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h)" ] || fail "jobs still queued after 60 s: $(squeue)"
[ -f run/merged/grades.csv ] || fail "no merged CSV (merge log: $(cat run/logs/merge.out 2>/dev/null))"
for i in 1 2 3; do
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["shard"] == {"index": int(sys.argv[2]), "count": 3}, d["shard"]; assert len(d["submissions"]) == 2' \
    "run/shards/$i/grades.json" "$i" || fail "shard $i did not grade its two submissions"
  [ -f "run/shards/$i/junit.xml" ] || fail "shard $i wrote no JUnit XML"
done
mapfile -t list <run/submissions.txt
"$SHEEN" grade "${list[@]}" --jobs 2 --out unsharded >unsharded.out || fail "unsharded run: $(tail -3 unsharded.out)"
cmp run/merged/grades.csv unsharded/grades.csv || fail "merged CSV differs from the unsharded one"
[ "$(wc -l <unsharded/grades.csv)" -eq 7 ] || fail "the CSV does not have 6 rows"
echo "PASS: slurm_array"
