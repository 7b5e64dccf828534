#!/usr/bin/env bash
# Six features on random asymmetric unions (issue #16, item 5): the share of runs that end at the
# target pose with the plain law and with each remedy tried, over the same random objects and
# starts (model_free_union_batch: 1-2 lobes on an ellipsoid body, start 2 mm / 0.05 rad from target
# 1, target 2 3 mm / 0.08 rad from it, the thesis's open loop; model normals, and the curved line
# where the remedy does not need L at the target). Writes
# bench/results/fold_study/<variant>_seed<S>.json and regenerates the table of docs/results.md.
#   bench/run-fold-study.sh            (4 variants x 2 seeds x 20 cases: about 15 min on the 2-core VM)
# Environment: BUILD (build tree, default build), CASES (default 20), SEEDS (default "11 12").
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
RESULTS=bench/results/fold_study
mkdir -p "$RESULTS"
run() {  # name, then the tool's options
  local name=$1 seed
  shift
  for seed in ${SEEDS:-11 12}; do
    "$BUILD/bin/model_free_union_batch" --cases "${CASES:-20}" --seed "$seed" "$@" \
      --json "$RESULTS/${name}_seed${seed}.json" > "out/fold_study_${name}_${seed}.txt" &
  done
  wait
}
mkdir -p out
run plain --methods model,curved_line
run mean --methods model --interaction mean
run i3 --methods model,curved_line --features xg,yg,alpha,sqrt_a,l1,i3_over_a5
run i3_mean --methods model --features xg,yg,alpha,sqrt_a,l1,i3_over_a5 --interaction mean
python3 tools/bench_tables.py --write
