#!/usr/bin/env bash
# Renders the hicolor PNGs from io.geocover.GeoCover.svg. The PNGs are committed, so neither a
# build nor a fresh machine needs this; run it after changing the SVG (needs rsvg-convert from
# Debian's librsvg2-bin).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
command -v rsvg-convert >/dev/null || { echo "render.sh: rsvg-convert missing (apt-get install librsvg2-bin)" >&2; exit 1; }
for size in 16 22 24 32 48 64 128 256; do
  rsvg-convert -w "$size" -h "$size" io.geocover.GeoCover.svg -o "io.geocover.GeoCover-$size.png"
done
