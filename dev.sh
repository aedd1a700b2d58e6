#!/usr/bin/env bash
# VisNav developer entry point: installs what is missing, builds, and runs or tests.
#   ./dev.sh run    install missing Debian packages, build (RelWithDebInfo), open the operator
#                   window (build/bin/visnav); extra arguments go to visnav (--world, --seed, ...)
#   ./dev.sh test   the same set-up, the whole test suite through CTest (extra arguments go to
#                   ctest), the .deb check (packaging/check-package.sh), then the safety
#                   stages (VISNAV_SAFETY=0 leaves them out). Prints each stage's time.
#   ./dev.sh safety the safety stages alone (docs/safety.md): core tests under AddressSanitizer
#                   + UBSan and the libFuzzer targets (one clang tree, build-asan), engine and
#                   render-service tests under ThreadSanitizer (build-tsan), then every fuzz
#                   target for FUZZ_SECONDS (default 10) each.
#   ./dev.sh asan | tsan | fuzz [SECONDS]   one safety stage alone; `./dev.sh fuzz 600` is the
#                   long fuzzing run (docs/safety.md)
#   ./dev.sh fuzz-gate [SECONDS]   the test command's fixed-seed fuzzing, for longer: a clean
#                   60 s here means the test command's 10 s cannot find a crash
# Environment: BUILD_DIR (default: build), JOBS (default: nproc), FUZZ_SECONDS,
#   VISNAV_SAFETY=0 (`test` without the safety stages, for a quick local run).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
mode=${1:-run}
start=$SECONDS
shift || true

# ccache: paths relative to the checkout and no working directory in the hash, so a fresh
# clone elsewhere (CI) reuses the objects a previous build of the same sources made.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}

# Debian 12 packages the build, the tests and the run need.
packages=(
  cmake g++ make ninja-build ccache pkg-config git
  qt6-base-dev libqt6svg6 libopencv-dev libeigen3-dev libopenscenegraph-dev libsqlite3-dev nlohmann-json3-dev
  qt6-charts-dev libqt6charts6 libqt6opengl6-dev qt6-websockets-dev libqt6websockets6 dpkg-dev libsdl2-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  xvfb xauth
  clang-14 libclang-rt-14-dev
  desktop-file-utils appstream
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The time each stage took, printed as it ends and again together by `summary`.
stage_times=()
stage_done() {
  stage_times+=("$1: $2 s")
  echo "dev.sh: $1 took $2 s"
}
summary() {
  echo "dev.sh: stage times:"
  local line
  for line in "${stage_times[@]}"; do echo "dev.sh:   $line"; done
}

configure_and_build() {
  local t0=$SECONDS
  configure_tree "$build"
  cmake --build "$build" -j "$jobs"
  stage_done build $((SECONDS - t0))
}

# A sanitizer stage: configure build-<name> with extra CMake options, build the given targets,
# run the tests listed in <build dir>/<list>. Every sanitizer finding is fatal (halt_on_error).
sanitizer_stage() {
  local name=$1 list=$2 targets=$3
  shift 3
  local dir=$root/build-$name t0=$SECONDS
  # Explicit `|| return 1`: the stages also run as `stage || failed+=...` (errexit is off there).
  configure_tree "$dir" "$@" || return 1
  # shellcheck disable=SC2086 # targets is a list
  cmake --build "$dir" -j "$jobs" --target $targets || return 1
  local build_s=$((SECONDS - t0)) regex
  regex="^($(paste -sd'|' "$dir/$list"))\$"
  (cd "$dir" &&
    ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$root/cmake/sanitizers/tsan.supp" \
    LSAN_OPTIONS="suppressions=$root/cmake/sanitizers/lsan.supp" \
    ctest --output-on-failure -j "$jobs" -R "$regex") || return 1
  stage_done "stage $name (build $build_s s, tests $((SECONDS - t0 - build_s)) s)" $((SECONDS - t0))
}

# Every tree is built by Ninja: its no-op check of the ~100 test targets takes a second where
# Make's took 16 s, and `--target package` checks them twice (docs/benchmarks.md, CI time).
configure_tree() {
  local dir=$1
  shift
  cmake -G Ninja -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null 2>&1 &&
    return 0
  # A tree configured before with another compiler or generator cannot switch in place:
  # configure it afresh (ccache still has the objects of the same compiler and generator).
  echo "dev.sh: configuring $dir afresh" >&2
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
  cmake -G Ninja -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null ||
    return 1
}

# One clang tree for AddressSanitizer + UBSan and for the fuzzers, so core is compiled once for
# both: everything is instrumented with -fsanitize=fuzzer-no-link,address,undefined
# (cmake/VisNavSanitize.cmake); the core tests link ASan + UBSan, the fuzz_* targets libFuzzer.
asan_dir=$root/build-asan
asan_options=(-DVISNAV_FUZZ=ON -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14)
asan_stage() {
  sanitizer_stage asan core-tests.txt "visnav_core_tests visnav_fuzzers make_map_seed" \
    "${asan_options[@]}"
}
tsan_stage() {
  sanitizer_stage tsan engine-tests.txt visnav_engine_tests -DVISNAV_SANITIZE=thread
}

# Every libFuzzer target of tests/fuzz: first the fixed crashes (tests/fuzz/regressions/<t>/),
# then `seconds` of fuzzing. A crash leaves its input in build-asan/artifacts/.
#   mode "gate" (./dev.sh test): from the seeds only (tests/fuzz/corpus/<t>/) with a fixed
#     -seed, so every run explores the same inputs in the same order and a longer run with that
#     seed (./dev.sh fuzz-gate 60) has checked, in advance, everything a shorter one will reach:
#     the test command's verdict does not depend on luck.
#   mode "explore" (./dev.sh fuzz): a random seed, and the corpus earlier runs grew
#     (build-asan/corpus/<t>/): the long runs that find new crashes (docs/safety.md).
fuzz_stage() {
  local seconds=$1 mode=${2:-explore} dir=$asan_dir t0=$SECONDS
  configure_tree "$dir" "${asan_options[@]}" || return 1
  cmake --build "$dir" -j "$jobs" --target visnav_fuzzers || return 1
  local build_s=$((SECONDS - t0))
  mkdir -p "$dir/artifacts" || return 1
  local fuzz_tmp=${TMPDIR:-/tmp}
  [ -d /dev/shm ] && [ -w /dev/shm ] && fuzz_tmp=/dev/shm
  # Each fuzzer is one process on one core: `jobs` of them at once, each with its own log and
  # scratch folder; their reports are printed in the targets' order once all have ended.
  local t targets=() failed_targets=()
  while read -r t; do
    [ -n "$t" ] || continue
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
    targets+=("$t")
    rm -f "$dir/artifacts/$t.status"
    (fuzz_one "$t" "$seconds" "$mode" "$dir" "$fuzz_tmp"; echo $? >"$dir/artifacts/$t.status") \
      >"$dir/artifacts/$t.report" 2>&1 &
  done <"$dir/fuzz-targets.txt"
  wait
  for t in "${targets[@]}"; do
    cat "$dir/artifacts/$t.report"
    [ "$(cat "$dir/artifacts/$t.status" 2>/dev/null)" = 0 ] || failed_targets+=("$t")
  done
  [ ${#failed_targets[@]} -eq 0 ] || { echo "dev.sh: fuzz failed: ${failed_targets[*]}" >&2; return 1; }
  stage_done "stage fuzz $mode (build $build_s s, $seconds s per target, $jobs at once)" \
    $((SECONDS - t0))
}

# One fuzz target of fuzz_stage: its regressions, then `seconds` of fuzzing.
fuzz_one() {
  local t=$1 seconds=$2 mode=$3 dir=$4 fuzz_tmp=$5
  local seeds=$root/tests/fuzz/corpus/${t#fuzz_} regressions=$root/tests/fuzz/regressions/${t#fuzz_}
  local grown=$dir/corpus/$t scratch=$fuzz_tmp
  if [ "$mode" = gate ]; then
    grown=$dir/gate-corpus/$t scratch=$fuzz_tmp/visnav-fuzz-gate-$t
    rm -rf "$grown" "$scratch"
    mkdir -p "$scratch" || return 1
  fi
  mkdir -p "$grown" || return 1
  [ -d "$seeds" ] || seeds=$grown
  if compgen -G "$regressions/*" >/dev/null; then
    "$dir/bin/$t" "$regressions"/* </dev/null >"$dir/artifacts/$t.regressions.log" 2>&1 ||
      { cat "$dir/artifacts/$t.regressions.log"; echo "dev.sh: $t: a fixed crash is back" >&2; return 1; }
  fi
  # Scratch files (the parsers take paths; map import writes SQLite with synchronous=FULL) in
  # memory when /dev/shm is there: 3-4x the executions of a disk-backed /tmp.
  local asan=halt_on_error=1:abort_on_error=1:detect_leaks=1 ubsan=halt_on_error=1:print_stacktrace=1
  local common=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1)
  if [ "$mode" = gate ]; then
    # The same inputs in the same order in every run and every checkout: a fixed seed; no
    # periodic corpus reload (a timer); no ASLR, and the same environment and argument
    # strings (paths relative to build-asan), because libFuzzer's comparison dictionary
    # records operand values, pointers among them, and stack addresses move with the
    # environment; scratch files under one fixed name (tests/fuzz/scratch_file.h).
    (cd "$dir" && env -i PATH=/usr/local/bin:/usr/bin:/bin TMPDIR="$scratch" VISNAV_FUZZ_GATE=1 \
      ASAN_OPTIONS=$asan UBSAN_OPTIONS=$ubsan \
      setarch -R "./bin/$t" "gate-corpus/$t" "../tests/fuzz/corpus/${t#fuzz_}" -seed=1 -reload=0 \
      -max_total_time="$(printf %05d "$seconds")" "${common[@]}" -artifact_prefix="artifacts/$t-" \
      </dev/null >"artifacts/$t.log" 2>&1)
  else
    TMPDIR=$scratch ASAN_OPTIONS=$asan UBSAN_OPTIONS=$ubsan \
      "$dir/bin/$t" "$grown" "$seeds" -max_total_time="$seconds" "${common[@]}" \
      -artifact_prefix="$dir/artifacts/$t-" </dev/null >"$dir/artifacts/$t.log" 2>&1
  fi || { tail -60 "$dir/artifacts/$t.log"; echo "dev.sh: $t found a crash (input in $dir/artifacts)" >&2; return 1; }
  local runs cov
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/artifacts/$t.log")
  cov=$(grep -o 'cov: [0-9]*' "$dir/artifacts/$t.log" | tail -1 | tr -dc 0-9)
  echo "dev.sh: $t: $runs executions in $seconds s, $cov edges, no crash"
  [ "$mode" != gate ] || rm -rf "$scratch"
}

# All three, each even when an earlier one failed, so one run reports every finding.
failed=()
run_safety_stages() {
  asan_stage || failed+=(asan)
  tsan_stage || failed+=(tsan)
  fuzz_stage "${FUZZ_SECONDS:-10}" gate || failed+=(fuzz)
}

case "$mode" in
  run)
    install_missing
    configure_and_build
    # The operator window. The headless job (no display needed) is `build/bin/visnav-cli demo`.
    if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}${QT_QPA_PLATFORM:-}" ]; then
      echo "dev.sh: no display (DISPLAY and WAYLAND_DISPLAY are unset); the operator window needs" >&2
      echo "        one. Headless: $build/bin/visnav-cli demo, or xvfb-run -a $build/bin/visnav" >&2
      exit 1
    fi
    exec "$build/bin/visnav" "$@"
    ;;
  test)
    install_missing
    configure_and_build
    t0=$SECONDS
    (cd "$build" && ctest --output-on-failure -j "$jobs" "$@") || failed+=(tests)
    stage_done tests $((SECONDS - t0))
    # The .deb: built, unpacked into a temporary root and run from there (docs/packaging.md).
    t0=$SECONDS
    "$root/packaging/check-package.sh" "$build" || failed+=(package)
    stage_done package $((SECONDS - t0))
    # The sanitizer builds and the fuzzers (docs/safety.md); VISNAV_SAFETY=0 skips them.
    if [ "${VISNAV_SAFETY:-1}" != 0 ]; then
      run_safety_stages
    fi
    summary
    echo "dev.sh: build and tests took $((SECONDS - start)) s"
    [ ${#failed[@]} -eq 0 ] || { echo "dev.sh: FAILED stages: ${failed[*]}" >&2; exit 1; }
    ;;
  safety)
    install_missing
    run_safety_stages
    summary
    echo "dev.sh: safety stages took $((SECONDS - start)) s"
    [ ${#failed[@]} -eq 0 ] || { echo "dev.sh: FAILED stages: ${failed[*]}" >&2; exit 1; }
    ;;
  asan) asan_stage ;;
  tsan) tsan_stage ;;
  fuzz) fuzz_stage "${1:-${FUZZ_SECONDS:-600}}" explore ;;
  fuzz-gate) fuzz_stage "${1:-${FUZZ_SECONDS:-10}}" gate ;;
  *)
    echo "usage: $0 run|test [args...] | safety | asan | tsan | fuzz [SECONDS] | fuzz-gate [SECONDS]" >&2
    exit 2
    ;;
esac
