#!/usr/bin/env bash
# Runs every campaign of bringup/campaigns/ (sonoservo campaign, docs/formats.md#campaign-files) into
# out/campaigns/<name>/ and records its summary and table as bench/results/campaigns/<name>.json and
# <name>.csv; then regenerates the tables (tools/bench_tables.py --write: the campaign table of
# docs/results.md). Commit the records with the docs. tests/campaign checks that the first runs of
# each record reproduce.
#   bench/run-campaigns.sh [NAME ...]      (default: every campaign; about 4 min on the 2-core VM)
# Environment: BUILD (build tree, default build), JOBS (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
RESULTS=bench/results/campaigns
mkdir -p "$RESULTS"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in bringup/campaigns/*.yaml; do names+=("$(basename "$f" .yaml)"); done
fi
for name in "${names[@]}"; do
  echo "== $name (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  rm -rf "out/campaigns/$name"
  "$BUILD/bin/sonoservo" campaign "bringup/campaigns/$name.yaml" --out "out/campaigns/$name" --jobs "${JOBS:-$(nproc)}"
  cp "out/campaigns/$name/summary.json" "$RESULTS/$name.json"
  cp "out/campaigns/$name/runs.csv" "$RESULTS/$name.csv"
done
python3 tools/bench_tables.py --write
