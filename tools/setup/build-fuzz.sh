#!/usr/bin/env bash
# Configures and builds the libFuzzer targets (fuzz/, docs/fuzzing.md) into ${FUZZ_BUILD_DIR:-build-fuzz}:
# clang, ASan + UBSan + libFuzzer coverage on every project library, only the `fuzzers` target
# and what it links (no tests, benchmarks or CLI). A unity build (8 sources per compile unit, as the
# ASan tree): 178-182 s instead of 331 s on the 2-core VM (2026-12-21).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$top/build-fuzz}
jobs=${JOBS:-$(nproc)}
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSONOSERVO_BUILD_FUZZERS=ON -DSONOSERVO_BUILD_TESTS=OFF -DSONOSERVO_BUILD_BENCHMARKS=OFF \
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 "$@" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target fuzzers
# The commit the fuzzers were built from, for the campaign's records (bench/fuzz/run-fuzz-campaign.sh).
commit=$(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$top" diff --quiet HEAD -- fuzz components hardware idl 2>/dev/null || commit="$commit+local changes"
echo "$commit" > "$build/source_commit"
