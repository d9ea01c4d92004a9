#!/usr/bin/env bash
# Merges the shard directories of a Slurm array sweep (scripts/slurm/sweep.sbatch) into
# $BASE/merged: summary.json with the totals of the whole sweep and one corpus.sqlite.
# scripts/slurm/submit.sh queues it with --dependency=afterok:<array job>, so it starts only
# when every task has succeeded. It needs one CPU and a few minutes at most; on a real
# cluster give it the same --partition as the array and a short --time.
#SBATCH --job-name=fraccol-merge
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
: "${BASE:?set BASE (the output directory of the sweep) with --export}"
: "${FRACCOL:?set FRACCOL (absolute path of the fraccol binary) with --export}"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

shopt -s nullglob
shards=("$BASE"/shard-*)
((${#shards[@]} > 0)) || { echo "fraccol merge: no $BASE/shard-* directories" >&2; exit 2; }
echo "fraccol merge: ${#shards[@]} shards of $BASE on $(hostname)"
exec "$FRACCOL" merge "${shards[@]}" --out "$BASE/merged"
