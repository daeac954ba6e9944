#!/usr/bin/env bash
# packaging/package.sh BUILD_DIR — builds the Debian package in a configured and built tree
# (`cpack -G DEB`) and checks it as a user's machine would see it: the files it holds, its
# Depends, that apt can resolve them, and that the programs unpacked into a scratch root run and
# find every plugin through the relative <bin>/../lib/geocover/plugins. Prints one line on
# success, one clear line on stderr and exit 1 on any problem.
set -euo pipefail

fail() {
  echo "package.sh: $*" >&2
  exit 1
}

[ $# -eq 1 ] || fail "usage: packaging/package.sh BUILD_DIR (a configured and built build tree)"
build=$(cd "$1" 2>/dev/null && pwd) || fail "$1: no such directory"
[ -f "$build/CPackConfig.cmake" ] ||
  fail "$build: no CPackConfig.cmake (not a configured GeoCover build tree?)"
for tool in cpack dpkg-deb dpkg-shlibdeps file apt-get; do
  command -v "$tool" >/dev/null || fail "$tool not found (packaging/setup.sh installs it)"
done

app_id=io.geocover.GeoCover
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="$build/package"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$out"
rm -f "$out"/geocover_*.deb

# --- build -------------------------------------------------------------------------------------
log="$out/cpack.log"
(cd "$build" && cpack -G DEB -B "$out") >"$log" 2>&1 || fail "cpack failed, see $log"
debs=("$out"/geocover_*.deb)
[ -f "${debs[0]}" ] || fail "cpack made no geocover_*.deb in $out, see $log"
[ ${#debs[@]} -eq 1 ] || fail "cpack made ${#debs[@]} packages in $out, expected one"
deb=${debs[0]}

# --- control fields ----------------------------------------------------------------------------
field() { dpkg-deb -f "$deb" "$1"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
[ "$(field Package)" = geocover ] || fail "$deb: Package is '$(field Package)', not geocover"
[ "$(field Version)" = "$version" ] ||
  fail "$deb: Version is '$(field Version)', the project's is '$version'"
[ "$(field Section)" = science ] || fail "$deb: Section is '$(field Section)', not science"
depends=", $(field Depends | tr -d '\n')"
# qt6-qpa-plugins and friends are added by hand; libqt6core6 and libc6 show dpkg-shlibdeps ran.
for pkg in qt6-qpa-plugins libqt63drender6 libqt6opengl6 libgl1-mesa-dri libqt6core6 libc6; do
  grep -Eq ", *$pkg( |,|$)" <<<"$depends" ||
    fail "$deb: Depends lacks $pkg (Depends: ${depends#, })"
done

# --- contents ----------------------------------------------------------------------------------
dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./||' >"$scratch/contents"
has() { grep -qxF "$1" "$scratch/contents" || fail "$deb lacks $1"; }
has usr/bin/geocover-cli
# The GUI when this tree builds it (cpack builds every target first, so its binary is there).
if [ -e "$build/bin/geocover" ]; then
  has usr/bin/geocover
fi
plugins=("$build"/lib/geocover/plugins/*.so)
[ -f "${plugins[0]}" ] || fail "$build/lib/geocover/plugins holds no plugin"
# Every plugin GeoCover ships, by file (libgeocover_<kind>_<id>.so): one that was not built is
# missed here rather than silently left out of the package and the listing checks below.
for name in importer_step criterion_direct criterion_indirect coverage_geodesic \
            coverage_optimise travel_boustrophedon travel_tsp post_kuka-krl post_abb-rapid \
            post_gcode kinematics_opw kinematics_kdl; do
  [ -f "$build/lib/geocover/plugins/libgeocover_$name.so" ] ||
    fail "$build/lib/geocover/plugins has no libgeocover_$name.so"
done
for plugin in "${plugins[@]}"; do
  has "usr/lib/geocover/plugins/$(basename "$plugin")"
done
has "usr/share/applications/$app_id.desktop"
has "usr/share/metainfo/$app_id.metainfo.xml"
has "usr/share/mime/packages/$app_id.xml"
has usr/share/man/man1/geocover-cli.1.gz
for size in 16 22 24 32 48 64 128 256; do
  has "usr/share/icons/hicolor/${size}x$size/apps/$app_id.png"
done
has "usr/share/icons/hicolor/scalable/apps/$app_id.svg"
# GeoCover's robot models (resources/robots), every one of them.
for urdf in "$here/../resources/robots/"*.urdf; do
  has "usr/share/geocover/robots/$(basename "$urdf")"
done
# Nothing else: no test programs, headers or static libraries.
unexpected=$(grep -v '/$' "$scratch/contents" |
  grep -Ev '^usr/(bin/geocover(-cli)?|lib/geocover/plugins/[^/]+\.so|share/(applications|metainfo|mime/packages|man/man1|icons/hicolor/[^/]+/apps)/[^/]+|share/geocover/robots/[^/]+\.urdf)$' |
  head -1 || true)
[ -z "$unexpected" ] || fail "$deb holds an unexpected file: $unexpected"

# --- dependencies resolve ----------------------------------------------------------------------
# A simulation: apt works out what it would install and fails if a dependency cannot be had.
apt-get install -s -q "$deb" >"$scratch/apt.log" 2>&1 ||
  fail "apt-get install -s $deb: $(grep -E '^(E:| [^ ].*: Depends)' "$scratch/apt.log" | head -1)"

# --- the unpacked programs ---------------------------------------------------------------------
root="$scratch/root"
dpkg-deb -x "$deb" "$root"
missing=$(find "$root" -type f \( -path '*/bin/*' -o -name '*.so' \) -exec ldd {} + 2>/dev/null |
  grep -m1 'not found' || true)
[ -z "$missing" ] || fail "an unpacked program or plugin misses a library: ${missing# *}"

cli="$root/usr/bin/geocover-cli"
run() { # run NAME ARGS...: the unpacked CLI, without any plugin path from the environment
  local name=$1
  shift
  env -u GEOCOVER_PLUGIN_PATH "$cli" "$@" >"$scratch/$name.out" 2>"$scratch/$name.err" ||
    fail "unpacked geocover-cli $*: exit $?: $(tail -1 "$scratch/$name.err")"
}
run plugins plugins
plugin_dir="$root/usr/lib/geocover/plugins"
# "FILE STATE" per listed plugin: each entry's keys are sorted, "file" before "state" (the
# parameter schemas between them have neither key).
sed -n 's/^        "\(file\|state\)": "\(.*\)",\{0,1\}$/\2/p' "$scratch/plugins.out" |
  paste -d' ' - - >"$scratch/plugin-states"
for plugin in "${plugins[@]}"; do
  file="$plugin_dir/$(basename "$plugin")"
  grep -qxF "$file loaded" "$scratch/plugin-states" ||
    fail "unpacked geocover-cli plugins does not list $file as loaded ($(grep -F "$file" "$scratch/plugin-states" || echo absent))"
done
listed=$(wc -l <"$scratch/plugin-states")
[ "$listed" -eq ${#plugins[@]} ] ||
  fail "unpacked geocover-cli plugins lists $listed plugins, the build tree has ${#plugins[@]}"

mkdir "$scratch/work"
cd "$scratch/work"
run sample sample flat-plate -o plate.stl
run plan plan plate.stl --start 0,0,0 --criterion indirect -o plan.json
grep -Eq '"new_set_nodes": [1-9]' "$scratch/plan.out" ||
  fail "unpacked geocover-cli plan made no node on the flat-plate sample"
run travel travel plan.json --planner tsp -o path.json
run export export path.json --post kuka-krl -o inspect.src
{ [ -s inspect.src ] && [ -s inspect.dat ]; } ||
  fail "unpacked geocover-cli export --post kuka-krl wrote no inspect.src/.dat"

# --- desktop entry -----------------------------------------------------------------------------
if command -v desktop-file-validate >/dev/null; then
  desktop="$root/usr/share/applications/$app_id.desktop"
  problems=$(desktop-file-validate "$desktop" 2>&1 || true)
  [ -z "$problems" ] || fail "desktop-file-validate: $(head -1 <<<"$problems")"
fi

size=$(du -k "$deb" | cut -f1)
echo "== package OK: $deb (${size} KiB, $(grep -vc '/$' "$scratch/contents") files)"
