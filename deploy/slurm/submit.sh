#!/bin/bash
# Submits the shard array and the merge that waits for it: deploy/slurm/submit.sh [SHARDS]
# (from the repository root, after `cargo build --release`).
set -euo pipefail
SHARDS=${1:-40}
mkdir -p shards
array=$(sbatch --parsable --array="1-$SHARDS" deploy/slurm/table_build.sbatch)
sbatch --dependency="afterok:${array%%;*}" --export="ALL,SHARDS=$SHARDS" deploy/slurm/table_merge.sbatch
echo "array job $array; the merge starts when every shard succeeded"
