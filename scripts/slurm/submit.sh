#!/usr/bin/env bash
# Runs a fraccol sweep as a Slurm job array plus a dependent merge job.
#
#   scripts/slurm/submit.sh SWEEP.yaml BASE TASKS [extra sbatch options...]
#
# Submits scripts/slurm/sweep.sbatch as the array 0-(TASKS-1) (task I runs shard I/TASKS into
# BASE/shard-I), then scripts/slurm/merge.sbatch with --dependency=afterok:<array job>, which
# merges the shards into BASE/merged (summary.json, corpus.sqlite). Prints
#   array_job=<id>
#   merge_job=<id>
# Logs go to BASE/logs/. The extra options (e.g. --partition=cpu --time=02:00:00
# --cpus-per-task=4) are given to both jobs; see the header of sweep.sbatch. Environment:
# FRACCOL (default build/sumo_bridge/fraccol of this checkout, as scripts/build.sh builds it),
# SUMO_HOME (default /usr/share/sumo); both are passed to the jobs with --export, and so
# are the rest of the submitting environment (--export=ALL,...).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

if (($# < 3)); then
  echo "usage: $0 SWEEP.yaml BASE TASKS [extra sbatch options...]" >&2
  exit 2
fi
sweep=$1 base=$2 tasks=$3
shift 3
[[ $tasks =~ ^[1-9][0-9]*$ ]] || { echo "$0: TASKS must be a positive integer, not '$tasks'" >&2; exit 2; }
[[ -f $sweep ]] || { echo "$0: sweep file '$sweep' not found" >&2; exit 2; }
fraccol=${FRACCOL:-$root/build/sumo_bridge/fraccol}
[[ -x $fraccol ]] || { echo "$0: fraccol binary '$fraccol' not found (scripts/build.sh, or set FRACCOL)" >&2; exit 2; }

# The jobs may start in another directory, on another node: pass absolute paths.
sweep=$(cd "$(dirname "$sweep")" && pwd)/$(basename "$sweep")
mkdir -p "$base/logs"
base=$(cd "$base" && pwd)
fraccol=$(cd "$(dirname "$fraccol")" && pwd)/$(basename "$fraccol")
sumo_home=${SUMO_HOME:-/usr/share/sumo}
export_list="ALL,SWEEP=$sweep,BASE=$base,FRACCOL=$fraccol,SUMO_HOME=$sumo_home"

# --parsable prints "<id>" or "<id>;<cluster>".
array_job=$(sbatch --parsable --array="0-$((tasks - 1))" --export="$export_list" \
  --output="$base/logs/sweep-%A_%a.out" "$@" "$here/sweep.sbatch")
array_job=${array_job%%;*}
merge_job=$(sbatch --parsable --dependency="afterok:$array_job" --export="$export_list" \
  --output="$base/logs/merge-%j.out" "$@" "$here/merge.sbatch")
merge_job=${merge_job%%;*}
echo "array_job=$array_job"
echo "merge_job=$merge_job"
