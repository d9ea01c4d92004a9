#!/usr/bin/env bash
# One task of a fraccol sweep run as a Slurm job array: task I of N
# runs shard I/N of the sweep (runs I, I+N, I+2N, ... in matrix order) into $BASE/shard-I.
# Submit it with scripts/slurm/submit.sh, which also queues scripts/slurm/merge.sbatch to
# run once every task has succeeded. By hand:
#
#   sbatch --array=0-7 --export=ALL,SWEEP=/abs/sweep.yaml,BASE=/abs/out,FRACCOL=/abs/fraccol,\
#          SUMO_HOME=/usr/share/sumo scripts/slurm/sweep.sbatch
#
# The array must be 0-(N-1) (the shard index is SLURM_ARRAY_TASK_ID, the shard count
# SLURM_ARRAY_TASK_COUNT). SWEEP, BASE and FRACCOL must be absolute paths on a file system
# every node sees, and the fraccol build (with its source tree: networks/, scenarios/) and
# SUMO must be installed there too.
#
# On a real cluster, pass (to submit.sh or sbatch; command-line options override these):
#   --partition=NAME        the partition (queue) to run on; sinfo lists them
#   --time=HH:MM:SS         wall time per task: about (runs per shard / cpus) x time per run
#                           (fraccol prints each run's wall time; allow a margin)
#   --cpus-per-task=C       fraccol runs C simulations of its shard at once (--jobs C); each
#                           run is one single-threaded SUMO process plus a small scoring pool
#   --mem-per-cpu=SIZE      memory per simultaneous run: a run of scenarios/default.yaml
#                           peaked at 80 MB (VmHWM); denser traffic needs more
# A task that is requeued (node failure, preemption) continues where it stopped: --resume
# skips the runs already complete in its shard directory.
#SBATCH --job-name=fraccol-sweep
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
: "${SWEEP:?set SWEEP (absolute path of the sweep YAML) with --export}"
: "${BASE:?set BASE (absolute output directory) with --export}"
: "${FRACCOL:?set FRACCOL (absolute path of the fraccol binary) with --export}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(N-1)}"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

echo "fraccol sweep: shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT of $SWEEP on $(hostname)"
exec "$FRACCOL" sweep "$SWEEP" --out "$BASE/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
