#!/usr/bin/env bash
# Regenerates the sample bags in bags/ (see bags/README.md): for each bag, node + HIL plant
# + recorder run in real time over loopback DDS on their own ROS_DOMAIN_ID; the three bags
# are recorded in parallel (about 4 minutes in all). Usage: scripts/record_sample_bags.sh
# [OUT_DIR] (default bags/). ONLY="name ..." records a subset. BASE_DOMAIN (default 140) sets the first domain id.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-bags}"
BASE="${BASE_DOMAIN:-140}"
cargo build --release --quiet
BIN=target/release/wheel-reconfig
mkdir -p "$OUT"
LOGS="${LOG_DIR:-$(mktemp -d)}"
mkdir -p "$LOGS"
export RUST_LOG="${RUST_LOG:-info,rustdds=off}"

# record_one NAME DOMAIN PLANT_ARGS...
record_one() {
  local name="$1" domain="$2"; shift 2
  local log="$LOGS/$name"
  ROS_DOMAIN_ID=$domain $BIN record --out "$OUT/$name.mcap" --json >"$log.record.json" 2>"$log.record.log" &
  local rec=$!
  ROS_DOMAIN_ID=$domain $BIN node --params-file config/node.yaml >/dev/null 2>"$log.node.log" &
  local node=$!
  sleep 2
  ROS_DOMAIN_ID=$domain $BIN plant "$@" --json >"$log.plant.json" 2>"$log.plant.log"
  sleep 1
  kill -INT "$node"; wait "$node" || true
  kill -INT "$rec"; wait "$rec"
  echo "$name: $(tr -d '\n ' <"$log.record.json")"
}

ONLY="${ONLY:-dry_sand_slope sandy_loam_bump mixed_traverse}"
want() { [[ " $ONLY " == *" $1 "* ]]; }
want dry_sand_slope && record_one dry_sand_slope $((BASE + 0)) \
  --course config/courses/dry_sand_slope.yaml --duration 60 &
want sandy_loam_bump && record_one sandy_loam_bump $((BASE + 1)) \
  --course config/courses/sandy_loam_bump.yaml --duration 50 &
want mixed_traverse && record_one mixed_traverse $((BASE + 2)) \
  --course config/courses/mixed_traverse.yaml --duration 240 \
  --label-noise 0.05 --seed 3 --clock --clock-rate 10 &
wait
echo "logs and plant reports: $LOGS"
ls -l "$OUT"/*.mcap
