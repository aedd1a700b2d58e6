#!/usr/bin/env bash
# packaging/check-package.sh BUILD_DIR: build the Debian package and check it (docs/packaging.md).
#   1. `cmake --build BUILD_DIR --target package` (JOBS parallel jobs, default 1);
#   2. unpack the .deb with `dpkg-deb -x` into a temporary root; check its control fields,
#      that every file of the package is there and that no binary carries a run path;
#   3. run the unpacked visnav-cli --version, visnav --version and visnav-cli plugins, then a
#      short headless demo, all with an empty environment (no VISNAV_* variables, HOME in the
#      temporary root): the plugin, the world and the drive script it used must come from the
#      unpacked root, not from the build tree;
#   4. desktop-file-validate the desktop entry, appstreamcli validate the metainfo.
# Exits non-zero with a message naming the failed check. Needs dpkg-dev, desktop-file-utils,
# appstream and binutils (readelf).
set -euo pipefail

t0=$SECONDS
fail() {
  echo "check-package: FAILED: $*" >&2
  echo "check-package: took $((SECONDS - t0)) s" >&2
  exit 1
}
[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
[ -f "$1/CMakeCache.txt" ] || fail "$1 is not a configured build directory (no CMakeCache.txt)"
build=$(cd "$1" && pwd)
for tool in dpkg-deb desktop-file-validate appstreamcli readelf; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found (Debian packages: dpkg-dev desktop-file-utils appstream binutils)"
done

tmp=$(cd "$(mktemp -d)" && pwd -P)
trap 'rm -rf "$tmp"' EXIT
root=$tmp/root

# 1. Build the package. CPack prints the file it wrote.
cmake --build "$build" -j "${JOBS:-1}" --target package >"$tmp/package.log" 2>&1 ||
  { tail -40 "$tmp/package.log" >&2; fail "cmake --build $build --target package"; }
deb=$(sed -n 's/^CPack: - package: \(.*\.deb\) generated\.$/\1/p' "$tmp/package.log" | tail -1)
[ -n "$deb" ] && [ -f "$deb" ] || { cat "$tmp/package.log" >&2; fail "CPack reported no .deb"; }
echo "check-package: built $deb ($(du -h "$deb" | cut -f1))"

# 2. Unpack and look at it.
dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x $deb"
depends=$(dpkg-deb -f "$deb" Depends)
for dep in libc6 libqt6core6 libopencv-core406 libopenscenegraph161 libqt6svg6 qt6-qpa-plugins; do
  grep -qE "(^|, )$dep( |,|$)" <<<"$depends" || fail "Depends lacks $dep (shlibdeps?): $depends"
done
for f in usr/bin/visnav usr/bin/visnav-cli \
  usr/lib/visnav/plugins/libvisnav-plugin-sim-osg.so \
  usr/lib/visnav/plugins/libvisnav-plugin-opencv-camera.so \
  usr/lib/visnav/plugins/libvisnav-plugin-rosbridge.so \
  usr/share/visnav/worlds/default.json usr/share/visnav/scripts/default_drive.json \
  usr/share/applications/org.example.visnav.desktop \
  usr/share/metainfo/org.example.visnav.metainfo.xml \
  usr/share/icons/hicolor/scalable/apps/visnav.svg; do
  [ -e "$root/$f" ] || fail "the package has no /$f"
done
for f in "$root"/usr/bin/* "$root"/usr/lib/visnav/plugins/*.so; do
  if readelf -d "$f" | grep -qE 'R(UN)?PATH'; then
    fail "$f carries a run path: $(readelf -d "$f" | grep -E 'R(UN)?PATH')"
  fi
done

# 3. Run the unpacked programs with nothing from the environment.
mkdir -p "$tmp/home"
run() { env -i PATH=/usr/bin:/bin HOME="$tmp/home" "$@"; }
cli=$root/usr/bin/visnav-cli
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
out=$(run "$cli" --version 2>&1) || fail "visnav-cli --version: $out"
grep -q "^visnav-cli $version\$" <<<"$out" || fail "visnav-cli --version printed: $out"
out=$(run QT_QPA_PLATFORM=offscreen "$root/usr/bin/visnav" --version 2>&1) ||
  fail "visnav --version: $out"
grep -q "$version" <<<"$out" || fail "visnav --version printed: $out"
out=$(run "$cli" plugins 2>&1) || fail "visnav-cli plugins: $out"
for p in sim-osg opencv-camera rosbridge; do
  file=$(sed -n "s/^$p [^ ]* (ABI [0-9]*) //p" <<<"$out")
  [ -n "$file" ] && [ "$(realpath -m "$file")" = "$root/usr/lib/visnav/plugins/libvisnav-plugin-$p.so" ] ||
    fail "visnav-cli plugins does not list $p from the unpacked root: $out"
done
grep -q "skipped" <<<"$out" && fail "visnav-cli plugins skipped a plugin: $out"
demo_t0=$SECONDS
out=$(run "$cli" demo --no-render --json "$tmp/demo.json" 2>&1) || fail "visnav-cli demo: $out"
field() { sed -n "s/^  \"$1\": \"\(.*\)\",\?\$/\1/p" "$tmp/demo.json"; }
for key in plugin_file world_file drive_script_file; do
  value=$(realpath -m "$(field "$key")")
  case "$value" in
    "$root"/usr/*) ;;
    *) fail "the demo's $key is '$value', not in the unpacked root $root" ;;
  esac
done
case "$(field database)" in
  "$tmp/home"/*) ;;
  *) fail "the demo's database is '$(field database)', not under its HOME $tmp/home" ;;
esac
[ -z "$(field stop_reason)" ] || fail "the demo stopped: $(field stop_reason)"
grep -qE '"cycles": [1-9][0-9]*' "$tmp/demo.json" || fail "the demo ran no cycles"
grep -qE '"distance_driven_m": [0-9]*\.?[0-9]*[1-9]' "$tmp/demo.json" ||
  fail "the demo robot did not move"
echo "check-package: demo from the unpacked root: $(grep -o '"cycles": [0-9]*' "$tmp/demo.json"),"\
" plugin $(realpath -m "$(field plugin_file)" | sed "s|^$root|<root>|"), $((SECONDS - demo_t0)) s"

# 4. The desktop entry and the metainfo.
desktop=$root/usr/share/applications/org.example.visnav.desktop
out=$(desktop-file-validate "$desktop" 2>&1) || fail "desktop-file-validate: $out"
[ -z "$out" ] || fail "desktop-file-validate warns: $out"
exe=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
[ -x "$root/usr/bin/$exe" ] || fail "the desktop entry's Exec=$exe is not in /usr/bin"
icon=$(sed -n 's/^Icon=//p' "$desktop")
[ -f "$root/usr/share/icons/hicolor/scalable/apps/$icon.svg" ] ||
  fail "the desktop entry's Icon=$icon has no icon in the package"
out=$(appstreamcli validate --no-net --pedantic \
  "$root/usr/share/metainfo/org.example.visnav.metainfo.xml" 2>&1) ||
  fail "appstreamcli validate: $out"

echo "check-package: OK: $(basename "$deb") installs and runs from an unpacked root;" \
  "took $((SECONDS - t0)) s"
