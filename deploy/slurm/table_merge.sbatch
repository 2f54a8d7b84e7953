#!/bin/bash
# Joins the shard files of table_build.sbatch into one table (byte-identical to one
# `table build` of the grid). Submitted by deploy/slurm/submit.sh with
# --dependency=afterok:<array job id> and SHARDS exported.
#SBATCH --job-name=wr-table-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:10:00
#SBATCH --output=shards/slurm-merge-%j.out
set -euo pipefail
SHARDS=${SHARDS:-40}
BIN=${WHEEL_RECONFIG:-target/release/wheel-reconfig}
OUT=${OUT:-lookup_table_large.yaml}
files=()
for K in $(seq 1 "$SHARDS"); do files+=("shards/shard-$K-of-$SHARDS.yaml"); done
"$BIN" table merge --json --out "$OUT" "${files[@]}"
