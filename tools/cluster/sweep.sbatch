#!/bin/bash
# A pilsim sweep as a Slurm job array: one shard of the grid per array task (tools/cluster/README.md).
#
#   sbatch --array=1-N tools/cluster/sweep.sbatch
#
# Settings, from the environment (sbatch passes it on) or the defaults below:
#   PILSIM       the pilsim program                        (build/pilsim)
#   SCENARIO     the scenario file                         (assets/scenes/table_assembly.json)
#   OUT          the sweep's folder; shard K writes OUT/shard-K  (out/cluster)
#   SHARDS       N, the number of shards: the array's size  (SLURM_ARRAY_TASK_COUNT)
#   SWEEP_ARGS   more options for pilsim sweep: --world physical --perception camera
#                --methods ... --rates ... --reps ... --seed ...
#   JOBS         episodes in parallel within a task         (SLURM_CPUS_PER_TASK, else 1)
# Resources are sbatch's own options: --cpus-per-task, --mem, --time, --partition.
#SBATCH --job-name=pilsim-sweep
#SBATCH --output=pilsim-sweep-%A_%a.log
#SBATCH --cpus-per-task=1
set -euo pipefail
PILSIM=${PILSIM:-build/pilsim}
SCENARIO=${SCENARIO:-assets/scenes/table_assembly.json}
OUT=${OUT:-out/cluster}
K=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}
N=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS}}
JOBS=${JOBS:-${SLURM_CPUS_PER_TASK:-1}}
# --resume: a task that was pre-empted and requeued loses only the episodes it had in flight
# shellcheck disable=SC2086
exec "$PILSIM" sweep "$SCENARIO" $SWEEP_ARGS --shard "$K/$N" --jobs "$JOBS" --resume \
  --out "$OUT/shard-$K"
