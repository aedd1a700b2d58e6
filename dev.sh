#!/usr/bin/env bash
# VisNav developer entry point: installs what is missing, builds, and runs or tests.
#   ./dev.sh run    install missing Debian packages, build (RelWithDebInfo), open the operator
#                   window (build/bin/visnav); extra arguments go to visnav (--world, --seed, ...)
#   ./dev.sh test   the same set-up, then the whole test suite through CTest
# Environment: BUILD_DIR (default: build), JOBS (default: nproc).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}
mode=${1:-run}
shift || true

# ccache: paths relative to the checkout and no working directory in the hash, so a fresh
# clone elsewhere (CI) reuses the objects a previous build of the same sources made.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}

# Debian 12 packages the build, the tests and the run need.
packages=(
  cmake g++ make ccache pkg-config git
  qt6-base-dev libqt6svg6 libopencv-dev libeigen3-dev libopenscenegraph-dev libsqlite3-dev nlohmann-json3-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  xvfb xauth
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
    ;;
  *)
    echo "usage: $0 run|test [args...]" >&2
    exit 2
    ;;
esac
