#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the application icon resources/icons/posturelab.svg into the PNG sizes of the
# hicolor theme (packaging/icons/NxN.png, committed). Re-run it whenever the SVG changes.
# Needs rsvg-convert (librsvg2-bin) to draw the SVG at each size, since ImageMagick's SVG
# delegate ignores -density, and ImageMagick's convert to write plain, metadata-free PNGs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
svg=$here/../../resources/icons/posturelab.svg
for size in 16 22 24 32 48 64 128 256; do
  rsvg-convert --width "$size" --height "$size" --keep-aspect-ratio "$svg" |
    convert - -strip -define png:exclude-chunks=date,time "png32:$here/${size}x${size}.png"
done
