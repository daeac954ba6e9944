#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds everything (release preset), runs every
# test through ctest, builds and checks the Debian package, then the sanitizer and fuzzing run.
# Exits non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

geocover_install_packages
geocover_build release

# The independent G-code reader (npm registry); its test skips itself when npm is missing.
if command -v npm >/dev/null 2>&1; then
  npm install --prefix "$GEOCOVER_ROOT/build/release/npm" --no-audit --no-fund --no-save \
    gcode-parser@2.2.0 >/dev/null 2>&1 || echo "== npm install failed: the G-code reader test will be skipped"
else
  echo "== npm not found: the G-code reader test will be skipped"
fi

echo "== running the test suite"
cd "$GEOCOVER_ROOT"
ctest --preset release --timeout 600 "$@"

# The Debian package: built, its layout and dependencies checked, the unpacked CLI run.
echo "== building and checking the Debian package"
"$GEOCOVER_ROOT/packaging/package.sh" "$GEOCOVER_ROOT/build/release"

# AddressSanitizer + UBSan over the headless tests, then each libFuzzer target for a bounded time.
echo "== sanitizers and fuzzing"
"$GEOCOVER_ROOT/packaging/sanitize.sh"
