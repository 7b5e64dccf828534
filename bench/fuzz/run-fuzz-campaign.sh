#!/usr/bin/env bash
# Fuzz campaign (docs/fuzzing.md): every fuzz_* target of build-fuzz in turn, one libFuzzer
# process (no -jobs), pinned to one core, for FUZZ_RUNS executions (10 000 000) or
# FUZZ_MAX_SECONDS per target (0 = no time limit), whichever comes first. Starts from the
# committed corpus; new inputs go to ${FUZZ_WORK:-out/fuzz-campaign}/<target>/, crashes to
# .../crashes/. Each target's record is written as soon as it ends, to
# ${FUZZ_RESULTS:-bench/results/fuzz}/<target>.json (executions, exec/s, seconds, crashes, status,
# the commit fuzzed), so a campaign can be run in parts (FUZZ_TARGETS="a b" runs only those) and
# `tools/bench_tables.py` builds the table from whatever records exist.
# Exits non-zero when a target crashed, leaked or hung.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$top/build-fuzz}
runs=${FUZZ_RUNS:-10000000}
max_seconds=${FUZZ_MAX_SECONDS:-0}
work=${FUZZ_WORK:-$top/out/fuzz-campaign}
results=${FUZZ_RESULTS:-$top/bench/results/fuzz}
core=${FUZZ_CORE:-1}
# Shallow allocation stacks in reports, no fill of fresh allocations: ~1.3-1.6x the executions
# per second (the harnesses allocate per input); every check of ASan and UBSan stays on.
export ASAN_OPTIONS=${ASAN_OPTIONS:-malloc_context_size=4:max_malloc_fill_size=0:quarantine_size_mb=32}
mkdir -p "$work/crashes" "$results"
targets=${FUZZ_TARGETS:-$(cd "$build/bin" && ls fuzz_* | sed 's/^fuzz_//')}
# The commit the fuzzers were built from (tools/setup/build-fuzz.sh writes it), not the checkout's.
commit=$(cat "$build/source_commit" 2>/dev/null || echo "unknown (build-fuzz predates source_commit)")
status_all=0
for target in $targets; do
  bin="$build/bin/fuzz_$target"
  if [ ! -x "$bin" ]; then  # a misspelt name must not leave a record behind
    echo "fuzz campaign: no target $bin (names as in $build/bin without fuzz_)" >&2
    status_all=1
    continue
  fi
  mkdir -p "$work/$target"
  log="$work/$target.log"
  corpus_before=$(ls "$top/fuzz/corpus/$target" 2>/dev/null | wc -l)
  started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
  start=$(date +%s.%N)
  taskset -c "$core" "$bin" -runs="$runs" -max_total_time="$max_seconds" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="$work/crashes/$target-" "$work/$target" "$top/fuzz/corpus/$target" > "$log" 2>&1
  rc=$?
  end=$(date +%s.%N)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  crashes=$(ls "$work/crashes/$target-"* 2>/dev/null | wc -l)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f", b - a}')
  state=ok
  [ "$rc" -ne 0 ] && { state=failed; status_all=1; }
  [ "${execs:-0}" -lt "$runs" ] && [ "$state" = ok ] && state=time_limited
  printf 'fuzz campaign: %-22s %10s execs %8s exec/s %8.1f s  crashes %s  %s\n' "$target" "${execs:-0}" \
    "${rate:-0}" "$seconds" "$crashes" "$state"
  cat > "$results/$target.json" <<JSON
{
  "target": "$target",
  "started": "$started",
  "commit": "$commit",
  "machine": "$(nproc)-core VM, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), pinned to core $core, load average at the end $(cut -d' ' -f1-3 /proc/loadavg)",
  "compiler": "$(clang++ --version | head -1)",
  "flags": "-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all, RelWithDebInfo; -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=8192",
  "asan_options": "$ASAN_OPTIONS",
  "runs_requested": $runs,
  "max_seconds": $max_seconds,
  "executions": ${execs:-0},
  "exec_per_s": ${rate:-0},
  "seconds": $seconds,
  "peak_rss_mb": ${rss:-0},
  "crashes": $crashes,
  "exit_code": $rc,
  "status": "$state",
  "corpus_before": $corpus_before,
  "new_inputs": $(ls "$work/$target" | wc -l)
}
JSON
done
exit $status_all
