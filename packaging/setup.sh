#!/usr/bin/env bash
# Shared by run.sh and test.sh: installs the Debian packages GeoCover needs (only the missing
# ones), then configures and builds the given CMake preset with Ninja (ccache when present).
#   source packaging/setup.sh; geocover_setup <preset> [targets...]
set -euo pipefail

GEOCOVER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ccache: paths relative to the checkout, so a fresh clone in another folder reuses the cache.
export CCACHE_BASEDIR="$GEOCOVER_ROOT"
export CCACHE_NOHASHDIR=true

GEOCOVER_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config
  qt6-base-dev libqt6opengl6-dev qt6-3d-dev qt6-tools-dev qt6-l10n-tools qt6-qpa-plugins
  libeigen3-dev libassimp-dev libembree-dev libnanoflann-dev libtbb-dev libbenchmark-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev
  xvfb xauth libgl1-mesa-dri dpkg-dev file desktop-file-utils
  # test_report reads the inspection plan report back (pdftotext, pdftoppm).
  poppler-utils
  # The exact set cover and its LP lower bound (CBC, CLP).
  coinor-libcbc-dev
  # core/robot: URDF robot models (urdfdom) and the numeric IK / reference FK (orocos KDL).
  liburdfdom-dev liborocos-kdl-dev
  # core/motion: collision checks of the robot cell (FCL).
  libfcl-dev
  # sanitize.sh: clang with its sanitizer and libFuzzer runtimes, llvm-symbolizer for the reports.
  clang libclang-rt-14-dev llvm-14
)

geocover_install_packages() {
  local missing=()
  for pkg in "${GEOCOVER_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" \
      || missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "== installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

geocover_build() {
  local preset="$1"
  shift
  echo "== configuring ($preset)"
  cmake --preset "$preset" -S "$GEOCOVER_ROOT" >/dev/null
  echo "== building ($preset)"
  cmake --build --preset "$preset" -- "$@"
}
