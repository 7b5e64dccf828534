#!/usr/bin/env bash
# The sanitizer part of the test command (docs/sanitizers.md): two more build trees, each built only
# for the tests it runs, then their CTest suites.
#   build-asan  ASan + UBSan, DDS-free: every library below the DDS layer, its unit tests and the
#               DDS-free `sonoservo` CLI (inspect / features / sim) that test_cli and test_sim_imaging run.
#   build-tsan  TSan: the runtime (executor, transport on both vendors, components, intra-process
#               bus, parameters, topic tools) and its tests, on loopback.
# SANITIZERS=asan or tsan runs one tree only. Exits non-zero when a build or a test fails.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
jobs=${JOBS:-$(nproc)}
which=${SANITIZERS:-asan tsan}

# -O1 -g1: fast enough to run the simulations, line tables for the reports; asserts stay on (no NDEBUG).
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1"
        -DSONOSERVO_BUILD_BENCHMARKS=OFF -DSONOSERVO_WERROR=OFF)

# Unity builds (8 sources per compile unit), both trees: the libraries and tests parse Eigen, OpenCV,
# GoogleTest and the DDS headers once per unit instead of once per file: the ASan tree builds in
# 281 s instead of 661-722 s on the 2-core VM (fresh clone, 2026-12-21). Sources of one
# target must not define the same name in their anonymous namespaces (the tree would not compile).
asan_unity=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8)
# The CTest labels of those targets' tests: other areas' tests are registered in every tree too.
asan_labels='^(core|estimation|phantom|imaging|servo|cli|robot|hardware|graph|pipeline|oracle|recording)$'
asan_targets=(test_core test_estimation test_phantom test_imaging test_servo test_sim_modes
              test_sim_imaging test_model_free_unions test_cli test_robot_sim test_hardware test_pipeline
              test_visp_oracle test_mcap)
# Closed-loop runs of 20 s to 250 s each under ASan (docs/sanitizers.md has the figures): they
# repeat, thousands of times, the code their suite's shorter tests already run under ASan, and
# together would take ~30 min on 2 cores. They run in the Release tree only.
asan_long=(
  'ModelBasedUnion\.SixFeaturesRecoverThePose' 'ModelFreeUnions\.' 'ImagingReproduction\.'
  'Sampling/InteractionFiniteDifferences\.' 'ImagingSources\.RampedEdgesLetModelFreeServoing'
  'ImagingSources\.DesiredFeaturesComeFromTheTargetImage' 'ImagingSources\.FramesOptionWritesOnePicturePerFrame'
  'ImagingSources\.LabelVolumeRenderedAsBModeIsTracked' 'ModelFree\.StillPeriodBetweenTargets'
  'ModelFree\.CurvedLineReachesTheTarget' 'BMode\.RenderedImagesAndSnakeInTheLoopConverge'
  'SegmentationAccuracy\.TableOverSpeckleAndContrastLevels' 'ServoStateMachine\.ReproducesTheSimulatedLoop'
  'EllipsoidCrossing\.(SlsOnlyVariants|NoisyContoursStayWithinBounds|NoiseFreeAllMethods)'
  'SlicerRandomUnions\.EveryReturnedContourIsValid' 'Health\.SurvivesStillPeriod')
asan_exclude="_NOT_BUILT\$|$(IFS='|'; echo "${asan_long[*]}")"
tsan_exclude='_NOT_BUILT$'
# test_steady_allocator stays out: it asserts glibc malloc settings, and TSan replaces malloc.
tsan_labels='^dds$'
tsan_targets=(test_dds_runtime test_dds_transport test_dds_liveliness)

export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=0:abort_on_error=0"
export LSAN_OPTIONS="suppressions=$top/tools/setup/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# ignore_noninstrumented_modules: the vendor DDS libraries are not instrumented (tools/setup/tsan.supp).
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$top/tools/setup/tsan.supp"

status=0
summaries=()

# run_tree <name> <dir> <label regex> <excluded tests regex> <cmake options...> -- <targets...>
run_tree() {
  local name=$1 dir=$2 labels=$3 exclude=$4; shift 4
  local options=() targets=()
  while [[ $1 != -- ]]; do options+=("$1"); shift; done; shift
  targets=("$@")
  local start=$SECONDS
  mkdir -p "$dir"
  if ! cmake -S "$top" -B "$dir" "${common[@]}" "${options[@]}" > "$dir/configure.log" 2>&1; then
    cat "$dir/configure.log"; summaries+=("$name: configure failed"); status=1; return
  fi
  if ! cmake --build "$dir" -j "$jobs" --target "${targets[@]}"; then
    summaries+=("$name: build failed"); status=1; return
  fi
  local built=$SECONDS
  # The tests of executables this tree does not build appear as <target>_NOT_BUILT: not run here.
  (cd "$dir" && ctest --output-on-failure -j "$jobs" --timeout 900 -L "$labels" -E "$exclude" 2>&1) |
    tee "$dir/ctest.log"
  local rc=${PIPESTATUS[0]}
  [[ $rc -eq 0 ]] || status=1
  local line
  line=$(grep -E 'tests passed|No tests were found' "$dir/ctest.log" | tail -1)
  summaries+=("$name: ${line:-ctest exit $rc} (build $((built - start)) s, tests $((SECONDS - built)) s)")
}

for tree in $which; do
  case $tree in
    asan) run_tree "ASan+UBSan (build-asan)" "${ASAN_BUILD_DIR:-$top/build-asan}" "$asan_labels" "$asan_exclude" \
            -DSONOSERVO_SANITIZE=address,undefined -DSONOSERVO_WITH_DDS=OFF "${asan_unity[@]}" -- "${asan_targets[@]}" ;;
    tsan) run_tree "TSan (build-tsan)" "${TSAN_BUILD_DIR:-$top/build-tsan}" "$tsan_labels" "$tsan_exclude" \
            -DSONOSERVO_SANITIZE=thread "${asan_unity[@]}" -- "${tsan_targets[@]}" ;;
    *) echo "unknown sanitizer tree '$tree' (asan, tsan)" >&2; exit 2 ;;
  esac
done
for s in "${summaries[@]}"; do echo "sanitizers: $s"; done
exit $status
