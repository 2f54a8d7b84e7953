#!/bin/bash
# Builds the look-up table of config/table_grid_large.yaml as a Slurm job array, one shard per
# task (SLURM_ARRAY_TASK_ID = K of 1..N), then table_merge.sbatch joins the shards. Submit both
# from the repository root with deploy/slurm/submit.sh (the merge depends on the array: afterok).
#SBATCH --job-name=wr-table-build
#SBATCH --array=1-40
#SBATCH --cpus-per-task=2
#SBATCH --mem=512M
#SBATCH --time=01:00:00
#SBATCH --output=shards/slurm-%A_%a.out
set -euo pipefail
SHARDS=${SLURM_ARRAY_TASK_COUNT:-40}
K=${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=1-N)}
BIN=${WHEEL_RECONFIG:-target/release/wheel-reconfig}
GRID=${GRID:-config/table_grid_large.yaml}
mkdir -p shards
"$BIN" table build --grid "$GRID" --shard "$K/$SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-2}" --json \
  --out "shards/shard-$K-of-$SHARDS.yaml"
