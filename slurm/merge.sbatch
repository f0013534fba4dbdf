#!/usr/bin/env bash
# Merge the SHARDS shard files of the nightly sweep, append the summary to the history and
# redraw the trend chart (`.ci/nightly merge SHARDS`). Submit after the shard array:
#
#   sbatch --dependency=afterok:$JOB --export=ALL,SHARDS=4 slurm/merge.sbatch
#SBATCH --job-name=hotadvisor-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-merge-%j.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
exec .ci/nightly merge "${SHARDS:?set SHARDS to the number of shards, e.g. --export=ALL,SHARDS=4}"
