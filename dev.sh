#!/usr/bin/env bash
# VisNav developer entry point: installs what is missing, builds, and runs or tests.
#   ./dev.sh run    install missing Debian packages, build (RelWithDebInfo), open the operator
#                   window (build/bin/visnav); extra arguments go to visnav (--world, --seed, ...)
#   ./dev.sh test   the same set-up, then the whole test suite through CTest
#   ./dev.sh safety the safety stages (docs/safety.md): core tests under AddressSanitizer +
#                   UBSan (build-asan), engine tests under ThreadSanitizer (build-tsan), and
#                   every libFuzzer target for FUZZ_SECONDS (default 10) each (build-fuzz,
#                   clang). They join `test` once they have run clean here (docs/safety.md).
#   ./dev.sh asan | tsan | fuzz [SECONDS]   one safety stage alone; `./dev.sh fuzz 600` is the
#                   long fuzzing run (docs/safety.md)
# Environment: BUILD_DIR (default: build), JOBS (default: nproc), FUZZ_SECONDS.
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
  cmake g++ make ccache pkg-config git
  qt6-base-dev libqt6svg6 libopencv-dev libeigen3-dev libopenscenegraph-dev libsqlite3-dev nlohmann-json3-dev
  qt6-charts-dev libqt6charts6 dpkg-dev libsdl2-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  xvfb xauth
  clang-14 libclang-rt-14-dev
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

configure_and_build() {
  local t0=$SECONDS
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" -j "$jobs"
  echo "dev.sh: build took $((SECONDS - t0)) s"
}

# A sanitizer stage: configure build-<name> with extra CMake options, build one target, run the
# tests listed in <build dir>/<list>. Every sanitizer finding is fatal (halt_on_error).
sanitizer_stage() {
  local name=$1 list=$2 target=$3
  shift 3
  local dir=$root/build-$name t0=$SECONDS
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$dir" -j "$jobs" --target "$target"
  local regex
  regex="^($(paste -sd'|' "$dir/$list"))\$"
  (cd "$dir" &&
    ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/cmake/sanitizers/tsan.supp" \
    LSAN_OPTIONS="suppressions=$root/cmake/sanitizers/lsan.supp" \
    ctest --output-on-failure -j "$jobs" -R "$regex")
  echo "dev.sh: stage $name took $((SECONDS - t0)) s"
}

asan_stage() {
  sanitizer_stage asan core-tests.txt visnav_core_tests -DVISNAV_SANITIZE=address,undefined
}
tsan_stage() {
  sanitizer_stage tsan engine-tests.txt visnav_engine_tests -DVISNAV_SANITIZE=thread
}

# Every libFuzzer target of tests/fuzz: first the fixed crashes (tests/fuzz/regressions/<t>/),
# then `seconds` of fuzzing from the seeds (tests/fuzz/corpus/<t>/) and what earlier runs found
# (build-fuzz/corpus/<t>/). A crash leaves its input in build-fuzz/artifacts/.
fuzz_stage() {
  local seconds=$1 dir=$root/build-fuzz t0=$SECONDS
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVISNAV_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
  cmake --build "$dir" -j "$jobs" --target visnav_fuzzers
  mkdir -p "$dir/artifacts"
  local t
  while read -r t; do
    [ -n "$t" ] || continue
    local seeds=$root/tests/fuzz/corpus/${t#fuzz_} regressions=$root/tests/fuzz/regressions/${t#fuzz_}
    mkdir -p "$dir/corpus/$t"
    [ -d "$seeds" ] || seeds=$dir/corpus/$t
    if compgen -G "$regressions/*" >/dev/null; then
      "$dir/bin/$t" "$regressions"/* </dev/null >"$dir/artifacts/$t.regressions.log" 2>&1 ||
        { cat "$dir/artifacts/$t.regressions.log"; echo "dev.sh: $t: a fixed crash is back" >&2; return 1; }
    fi
    ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$dir/bin/$t" "$dir/corpus/$t" "$seeds" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$dir/artifacts/$t-" </dev/null >"$dir/artifacts/$t.log" 2>&1 ||
      { tail -60 "$dir/artifacts/$t.log"; echo "dev.sh: $t found a crash (input in $dir/artifacts)" >&2; return 1; }
    local runs cov
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/artifacts/$t.log")
    cov=$(grep -o 'cov: [0-9]*' "$dir/artifacts/$t.log" | tail -1)
    echo "dev.sh: $t: $runs executions in $seconds s, $cov edges, no crash"
  done <"$dir/fuzz-targets.txt"
  echo "dev.sh: stage fuzz took $((SECONDS - t0)) s"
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
    cd "$build"
    t0=$SECONDS
    ctest --output-on-failure -j "$jobs" "$@"
    echo "dev.sh: tests took $((SECONDS - t0)) s"
    echo "dev.sh: build and tests took $((SECONDS - start)) s"
    ;;
  safety)
    install_missing
    asan_stage
    tsan_stage
    fuzz_stage "${FUZZ_SECONDS:-10}"
    echo "dev.sh: safety stages took $((SECONDS - start)) s"
    ;;
  asan) asan_stage ;;
  tsan) tsan_stage ;;
  fuzz) fuzz_stage "${1:-${FUZZ_SECONDS:-600}}" ;;
  *)
    echo "usage: $0 run|test [args...] | safety | asan | tsan | fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
