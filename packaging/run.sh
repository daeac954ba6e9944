#!/usr/bin/env bash
# The main job: installs what is missing, builds, and starts GeoCover on a built-in sample panel
# — the GUI when there is a display, the headless demo when there is none.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

geocover_install_packages
# Only what the programs need: the two programs and the plugins they load (test.sh builds the
# rest — tests, benchmarks — in the same tree).
geocover_build release geocover geocover-cli geocover_plugins

bin="$GEOCOVER_ROOT/build/release/bin"
if [ -x "$bin/geocover" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec "$bin/geocover" --sample cylinder-cutouts "$@"
fi
echo "== no display (or no GUI built): running the headless demo"
exec "$bin/geocover-cli" demo "$@"
