#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs the whole CTest suite.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$top/tools/setup/install-deps.sh"
"$top/tools/setup/build.sh"
cd "${BUILD_DIR:-$top/build}"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600
# ASan+UBSan unit tests in the clang fuzz tree (which also builds the fuzzers), then the TSan tree
# (docs/sanitizers.md).
"$top/tools/setup/run-sanitizers.sh"
# libFuzzer smoke run: every fuzz target on its committed corpus, in the tree built above (docs/fuzzing.md).
FUZZ_NO_BUILD=1 FUZZ_SMOKE_SECONDS=${FUZZ_SMOKE_SECONDS:-5} "$top/tools/setup/run-fuzz-smoke.sh"
