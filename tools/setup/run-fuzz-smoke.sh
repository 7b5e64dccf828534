#!/usr/bin/env bash
# Short fuzz run of the test command: builds build-fuzz (tools/setup/build-fuzz.sh), then runs every
# fuzz_* target on its committed corpus (fuzz/corpus/<target>/) for a bounded number of runs.
# New inputs go to a scratch folder, never into the committed corpus. Exits non-zero on any crash,
# leak, sanitizer report or timeout; the last line is "fuzz: N passed, M failed".
#   FUZZ_SMOKE_RUNS (20000) and FUZZ_SMOKE_SECONDS (10): per target, whichever comes first.
#   FUZZ_NO_BUILD=1: use the existing build-fuzz as is.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$top/build-fuzz}
runs=${FUZZ_SMOKE_RUNS:-20000}
seconds=${FUZZ_SMOKE_SECONDS:-10}
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  "$top/tools/setup/build-fuzz.sh" || { echo "fuzz: build failed"; exit 1; }
fi
scratch=$(mktemp -d /tmp/sonoservo-fuzz-smoke.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
passed=0
failed=0
failures=""
for bin in "$build"/bin/fuzz_*; do
  target=$(basename "$bin")
  target=${target#fuzz_}
  corpus="$top/fuzz/corpus/$target"
  if [ ! -d "$corpus" ]; then
    echo "fuzz: $target has no corpus folder $corpus"
    failed=$((failed + 1)); failures="$failures $target"; continue
  fi
  mkdir -p "$scratch/$target"
  log="$scratch/$target.log"
  # -timeout: one input taking > 10 s is a hang; -rss_limit_mb / -malloc_limit_mb: an input that
  # makes the parser allocate > 2 GiB is a finding (sizes from outside must be bounded).
  if "$bin" -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
       -max_len=8192 -print_final_stats=1 -artifact_prefix="$scratch/$target-" \
       "$scratch/$target" "$corpus" > "$log" 2>&1; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz: $target ok (${execs:-?} runs)"
    passed=$((passed + 1))
  else
    echo "fuzz: $target FAILED"; tail -40 "$log"
    for a in "$scratch/$target"-*; do [ -e "$a" ] && echo "  reproducer: $(od -An -c "$a" | head -5)"; done
    failed=$((failed + 1)); failures="$failures $target"
  fi
done
echo "fuzz: $passed passed, $failed failed${failures:+ (failed:$failures)}"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
