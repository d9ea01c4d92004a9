#!/usr/bin/env bash
# The Slurm array test (issue "On a cluster"): starts a private single-node Slurm
# (test/slurm/local_slurm.sh), runs test/data/sweeps/slurm.yaml as a 4-task job array with
# its dependent merge job (scripts/slurm/submit.sh), runs the same sweep locally with
# `--jobs 2`, and checks that both give the same summary.json (byte for byte) and the same
# corpus (equal `sqlite3 .dump`, PRAGMA integrity_check ok).
#
#   test/slurm/slurm_array_test.sh FRACCOL_BINARY
#
# Exit 0 pass, 1 fail, 77 skipped (not root, slurm-wlm or munge missing, daemons not coming
# up): the reason is printed. The daemons it started are stopped on any exit; its scratch
# directory ($TMPDIR/fraccol_slurm_array.*) is removed when it passes.
set -uo pipefail

(($# == 1)) || { echo "usage: $0 FRACCOL_BINARY" >&2; exit 2; }
fraccol=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
sweep=$root/test/data/sweeps/slurm.yaml
tasks=4
wait_timeout=${SLURM_TEST_WAIT:-600}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export PATH=$PATH:/usr/sbin

began=$(date +%s.%N)
elapsed() { echo "$(date +%s.%N) $1" | awk '{printf "%.1f", $1 - $2}'; }
skip() { echo "SKIPPED slurm_array: $*"; exit 77; }
fail() { echo "FAILED slurm_array: $*"; exit 1; }

[[ $(id -u) -eq 0 ]] || skip "needs root to start munged, slurmctld and slurmd"
for b in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo scancel sqlite3; do
  command -v "$b" >/dev/null 2>&1 || skip "$b not installed (Debian packages slurm-wlm, munge, sqlite3)"
done
[[ -x $fraccol ]] || fail "fraccol binary '$fraccol' not found"
[[ -f $sweep ]] || fail "test sweep '$sweep' not found"

# Private to this run (two build trees may run the test at once); kept when it fails.
# munged wants every directory above its socket searchable by all.
work=$(mktemp -d "${TMPDIR:-/tmp}/fraccol_slurm_array.XXXXXX") || fail "mktemp failed"
chmod 755 "$work"
state=$work/slurm
base=$work/cluster
local_out=$work/local

trap '"$root/test/slurm/local_slurm.sh" stop "$state"' EXIT
up_began=$(date +%s.%N)
conf_line=$("$root/test/slurm/local_slurm.sh" start "$state")
rc=$?
((rc == 77)) && skip "local Slurm cannot run here (see above)"
((rc == 0)) || skip "the Slurm daemons did not come up (logs above)"
export "${conf_line?}"
echo "slurm daemons up in $(elapsed "$up_began") s ($SLURM_CONF)"

print_logs() {
  local f
  for f in "$base"/logs/*; do echo "--- $f"; cat "$f"; done
  scontrol -o show job 2>/dev/null
}

submitted=$(FRACCOL=$fraccol "$root/scripts/slurm/submit.sh" "$sweep" "$base" "$tasks") ||
  fail "submit.sh failed: $submitted"
echo "$submitted"
array_job=$(sed -n 's/^array_job=//p' <<<"$submitted")
merge_job=$(sed -n 's/^merge_job=//p' <<<"$submitted")
[[ -n $array_job && -n $merge_job ]] || fail "submit.sh printed no job ids"

# Wait for the merge job (it starts only after every array task succeeded).
wait_began=$SECONDS
while :; do
  line=$(scontrol -o show job "$merge_job" 2>&1) || { print_logs; fail "scontrol: $line"; }
  job_state=$(grep -o 'JobState=[A-Z_]*' <<<"$line")
  job_state=${job_state#JobState=}
  case $job_state in
    COMPLETED) break ;;
    PENDING | RUNNING | CONFIGURING | COMPLETING | REQUEUED) ;;
    *) print_logs; fail "merge job $merge_job ended $job_state" ;;
  esac
  if grep -q 'Reason=DependencyNeverSatisfied' <<<"$line"; then
    print_logs; fail "an array task failed, the merge job can never run"
  fi
  ((SECONDS - wait_began < wait_timeout)) || { print_logs; fail "jobs not done after $wait_timeout s"; }
  sleep 1
done
completed=$(scontrol -o show job "$array_job" | grep -c 'JobState=COMPLETED')
((completed == tasks)) || { print_logs; fail "$completed of $tasks array tasks COMPLETED"; }
echo "array job $array_job ($tasks tasks) and merge job $merge_job completed in $((SECONDS - wait_began)) s"

local_began=$(date +%s.%N)
"$fraccol" sweep "$sweep" --jobs 2 --out "$local_out" >"$work/local.log" 2>&1 ||
  { cat "$work/local.log"; fail "local sweep failed"; }
echo "local sweep (--jobs 2) in $(elapsed "$local_began") s"

merged=$base/merged
for dir in "$merged" "$local_out"; do
  for f in summary.json corpus.sqlite; do [[ -s $dir/$f ]] || fail "$dir/$f missing"; done
  check=$(sqlite3 "$dir/corpus.sqlite" 'PRAGMA integrity_check;')
  [[ $check == ok ]] || fail "PRAGMA integrity_check of $dir/corpus.sqlite: $check"
done
cmp "$merged/summary.json" "$local_out/summary.json" ||
  { diff "$merged/summary.json" "$local_out/summary.json" | head -40; fail "summary.json differs"; }
sqlite3 "$merged/corpus.sqlite" .dump >"$work/merged.sql"
sqlite3 "$local_out/corpus.sqlite" .dump >"$work/local.sql"
cmp -s "$work/merged.sql" "$work/local.sql" ||
  { diff "$work/merged.sql" "$work/local.sql" | head -40; fail "corpus dumps differ"; }
runs=$(sqlite3 "$merged/corpus.sqlite" 'SELECT count(*) FROM runs;')
conflicts=$(sqlite3 "$merged/corpus.sqlite" 'SELECT count(*) FROM conflicts;')
((runs == 4)) || fail "merged corpus has $runs runs, the sweep has 4"
((conflicts > 0)) || fail "the sweep produced no conflicts: nothing compared"

echo "PASSED slurm_array: $runs runs, $conflicts conflicts; merged = local; total $(elapsed "$began") s"
"$root/test/slurm/local_slurm.sh" stop "$state"
trap - EXIT
rm -rf "$work"
