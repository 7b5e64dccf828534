#!/usr/bin/env bash
# Runs every bench_* of a build tree into bench/results/<bench>.json, then regenerates the
# benchmark tables of docs/benchmarks.md from them (tools/bench_tables.py --write). Commit the JSON with the docs.
#
#   bench/run-benchmarks.sh [bench_core bench_slicer ...]   (default: all; bench_graph_latency
#                                                             runs whole graphs in real time, ~8 min;
#                                                             bench_record_soak records for 10 min)
# Environment: BUILD (build tree, default build), RESULTS (default bench/results),
#              CPU (core the single-threaded benchmarks are pinned to, default 1),
#              REPETITIONS (default 3; the tables use the median), GRAPH_ARGS (extra options of
#              bench_graph_latency, e.g. "--frames 300" for a quick look; not for the record).
# The machine should be idle: the figures are CPU times (or real times for DDS and the graph)
# and depend on what else runs. Each JSON records the date and load average (Google Benchmark's
# "context"; bench_graph_latency's "date"/"loadavg_at_end").
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
RESULTS=${RESULTS:-bench/results}
CPU=${CPU:-1}
REPETITIONS=${REPETITIONS:-3}
mkdir -p "$RESULTS"

# Single-threaded computations: pinned to one core.
pinned=(bench_core bench_visp_moments bench_slicer bench_estimation bench_imaging)
# Several processes / threads (DDS ping-pong, whole graphs): not pinned.
free=(bench_dds_transport bench_graph_latency bench_force_loop bench_record_soak)
selected=("$@")
[ ${#selected[@]} -gt 0 ] || selected=("${pinned[@]}" "${free[@]}")

run_google() {  # name, pin (yes|no)
  local name=$1 pin=$2 bin="$BUILD/bin/$1"
  local prefix=()
  [ "$pin" = yes ] && prefix=(taskset -c "$CPU")
  echo "== $name (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  "${prefix[@]}" "$bin" --benchmark_repetitions="$REPETITIONS" --benchmark_report_aggregates_only=true \
    --benchmark_out="$RESULTS/$name.json" --benchmark_out_format=json
}

for name in "${selected[@]}"; do
  if [ ! -x "$BUILD/bin/$name" ]; then
    echo "run-benchmarks: $BUILD/bin/$name is not built" >&2
    exit 2
  fi
  case " ${pinned[*]} " in *" $name "*) run_google "$name" yes; continue ;; esac
  case "$name" in
    bench_dds_transport) run_google "$name" no ;;
    bench_graph_latency)
      echo "== $name (load average $(cut -d' ' -f1-3 /proc/loadavg))"
      # shellcheck disable=SC2086
      "$BUILD/bin/$name" --jitter-frames 600 ${GRAPH_ARGS:-} --json "$RESULTS/$name.json" ;;
    bench_force_loop)
      echo "== $name (load average $(cut -d' ' -f1-3 /proc/loadavg))"
      "$BUILD/bin/$name" --seconds 60 --json "$RESULTS/$name.json" ;;
    bench_record_soak)  # 10 minutes of the graph's streams through `sonoservo record`
      echo "== $name (load average $(cut -d' ' -f1-3 /proc/loadavg))"
      "$BUILD/bin/$name" --seconds "${SOAK_SECONDS:-600}" --json "$RESULTS/$name.json" ;;
    *) echo "run-benchmarks: unknown benchmark $name" >&2; exit 2 ;;
  esac
done
python3 tools/bench_tables.py --write
