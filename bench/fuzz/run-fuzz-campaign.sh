#!/usr/bin/env bash
# Fuzz campaign (docs/fuzzing.md): every fuzz_* target of build-fuzz in turn, one libFuzzer
# process (no -jobs), pinned to one core, for FUZZ_RUNS executions (10 000 000) or
# FUZZ_MAX_SECONDS per target (0 = no time limit), whichever comes first. Starts from the committed corpus; new inputs go to
# ${FUZZ_WORK:-out/fuzz-campaign}/<target>/, crashes to .../crashes/. Writes
# ${FUZZ_JSON:-bench/results/fuzz.json}: per target executions, exec/s, seconds, crashes, status.
# Exits non-zero when a target crashed, leaked or hung. FUZZ_TARGETS="a b" runs only those.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$top/build-fuzz}
runs=${FUZZ_RUNS:-10000000}
max_seconds=${FUZZ_MAX_SECONDS:-0}
work=${FUZZ_WORK:-$top/out/fuzz-campaign}
json=${FUZZ_JSON:-$top/bench/results/fuzz.json}
core=${FUZZ_CORE:-1}
mkdir -p "$work/crashes" "$(dirname "$json")"
targets=${FUZZ_TARGETS:-$(cd "$build/bin" && ls fuzz_* | sed 's/^fuzz_//')}
rows=()
status_all=0
for target in $targets; do
  bin="$build/bin/fuzz_$target"
  mkdir -p "$work/$target"
  log="$work/$target.log"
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
  rows+=("$(printf '{"target": "%s", "executions": %s, "exec_per_s": %s, "seconds": %.1f, "peak_rss_mb": %s, "crashes": %s, "exit_code": %s, "status": "%s", "corpus_after": %s}' \
    "$target" "${execs:-0}" "${rate:-0}" "$seconds" "${rss:-0}" "$crashes" "$rc" "$state" \
    "$(ls "$work/$target" | wc -l)")")
done
{
  echo "{"
  echo "  \"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\","
  echo "  \"machine\": \"$(nproc)-core VM, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), one target at a time on core $core\","
  echo "  \"compiler\": \"$(clang++ --version | head -1)\","
  echo "  \"flags\": \"-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all, RelWithDebInfo\","
  echo "  \"runs_requested\": $runs,"
  echo "  \"max_seconds_per_target\": $max_seconds,"
  echo "  \"targets\": ["
  for i in "${!rows[@]}"; do
    sep=","; [ "$i" -eq $((${#rows[@]} - 1)) ] && sep=""
    echo "    ${rows[$i]}$sep"
  done
  echo "  ]"
  echo "}"
} > "$json"
echo "fuzz campaign: wrote $json"
exit $status_all
