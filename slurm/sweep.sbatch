#!/usr/bin/env bash
# One shard of the nightly sweep per Slurm array task (issue 14): task K of an array of
# SHARDS tasks runs `.ci/nightly shard K/SHARDS`, resuming its shard file if a killed run
# left one. Submit from the repository root, then the merge after every task:
#
#   JOB=$(sbatch --parsable --array=1-4 --export=ALL,SHARDS=4 slurm/sweep.sbatch)
#   sbatch --dependency=afterok:$JOB --export=ALL,SHARDS=4 slurm/merge.sbatch
#
# A task that was killed (scancel, node failure) is resubmitted alone and continues:
#
#   sbatch --array=3 --export=ALL,SHARDS=4 slurm/sweep.sbatch
#
# SHARDS must be the array size (a resubmitted task's own array is smaller), and must divide
# the grid's point count. Everything else (GRID, SCENARIO, OUT, HOTADVISOR) is as for
# .ci/nightly, taken from the submitting environment.
#SBATCH --job-name=hotadvisor-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-sweep-%A_%a.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
exec .ci/nightly shard "$SLURM_ARRAY_TASK_ID/${SHARDS:?set SHARDS to the array size, e.g. --export=ALL,SHARDS=4}"
