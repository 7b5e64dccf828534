#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs the whole CTest suite.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$top/tools/setup/install-deps.sh"
# npm oracles of the recording tests (tests/node).
"$top/tools/setup/install-node-tools.sh"
"$top/tools/setup/build.sh"
cd "${BUILD_DIR:-$top/build}"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600
# ASan+UBSan and TSan trees (docs/sanitizers.md).
"$top/tools/setup/run-sanitizers.sh"
# libFuzzer smoke run: every fuzz target on its committed corpus (docs/fuzzing.md).
FUZZ_SMOKE_SECONDS=${FUZZ_SMOKE_SECONDS:-5} "$top/tools/setup/run-fuzz-smoke.sh"
