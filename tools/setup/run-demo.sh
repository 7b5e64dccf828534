#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, then runs the full simulated servo
# graph (bringup/sim.launch.yaml: robot, imaging, segmentation, estimation, servo and command
# streamer as DDS components, on loopback) on the default scenario, and says where its results and
# plots are. LAUNCH=<file> picks another launch file, SCENARIO=<file> another scenario, DOMAIN=<n>
# another DDS domain, OUT_DIR=<dir> another output folder.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$top/tools/setup/install-deps.sh"
"$top/tools/setup/build.sh"
out=${OUT_DIR:-$top/out/demo}
args=(launch "${LAUNCH:-$top/bringup/sim.launch.yaml}" --out "$out")
if [[ -n "${SCENARIO:-}" ]]; then args+=(--scenario "$SCENARIO"); fi
if [[ -n "${DOMAIN:-}" ]]; then args+=(--domain "$DOMAIN"); fi
"${BUILD_DIR:-$top/build}/bin/sonoservo" "${args[@]}"
echo "demo: open $out/*.png; numbers in $out/summary.json, per-frame data in $out/trace.csv"
