#!/usr/bin/env bash
# README command 1: install the dependencies, build, and run csgm on the Aloe pair that Debian's
# opencv-doc installs (1282x1110, GT in pixels at image scale, 0 = unknown).  The default
# configuration holds 640x480 with 64 disparities, so csgm shrinks the pair by 4 (--scale 0.25:
# images INTER_AREA, GT nearest-neighbour and divided by 4, unknown GT stays unknown) and writes the
# scaled inputs next to the results.
# CSGM_BIN=/path/to/csgm skips the install and build steps (used by the tests).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${CSGM_BIN:-}" ]; then
  scripts/install_deps.sh
  scripts/build.sh --target csgm   # the command and what it links; scripts/run_tests.sh builds the rest
  CSGM_BIN=build/bin/csgm
fi
DATA=/usr/share/doc/opencv-doc/examples/data
OUT=${CSGM_EXAMPLE_OUT:-out/aloe}
for f in aloeL.jpg aloeR.jpg aloeGT.png; do
  if [ ! -f "$DATA/$f" ]; then
    echo "run_example: $DATA/$f not found (Debian package opencv-doc)" >&2
    exit 1
  fi
done
"$CSGM_BIN" run --left "$DATA/aloeL.jpg" --right "$DATA/aloeR.jpg" --gt "$DATA/aloeGT.png" --gt-scale 1 \
  --scale 0.25 --config default --out "$OUT"
echo "run_example: results in $OUT/ (disparity.png/.pfm, disparity_color.png, error.png, run.json;" \
     "scaled inputs left.png right.png gt.png)"
