#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, runs the default scenario and
# says where its results and plots are.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$top/tools/setup/install-deps.sh"
"$top/tools/setup/build.sh"
out=${OUT_DIR:-$top/out/demo}
scenario=${SCENARIO:-$top/bringup/scenarios/ellipsoid_model_l1.yaml}
"${BUILD_DIR:-$top/build}/bin/sonoservo" sim --scenario "$scenario" --out "$out"
echo "demo: open $out/*.png; numbers in $out/summary.json, per-frame data in $out/trace.csv"
