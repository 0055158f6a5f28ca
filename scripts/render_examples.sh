#!/usr/bin/env bash
# Renders one picture of each bundled example (scripts/examples/*.lua) into
# docs/images/NAME.png, the pictures the README shows. Run it after changing
# an example or the renderer, and commit the PNGs (they are deterministic:
# an unchanged model gives the same bytes).
# Usage: scripts/render_examples.sh [build-dir]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
versor="${1:-build}/bin/versor"
mkdir -p docs/images
for script in scripts/examples/*.lua; do
  name=$(basename "$script" .lua)
  "$versor" "$script" -o "docs/images/$name.png" --size 480x360 | grep '^wrote '
done
