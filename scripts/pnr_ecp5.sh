#!/usr/bin/env bash
# Place and route a census-sgm configuration (or one module of it) for a Lattice ECP5
# LFE5UM5G-85F with Yosys + nextpnr-ecp5 from PyPI (scripts/install_fpga_tools.sh), and report the
# post-route maximum frequency and utilisation.  Needs a configured build (build/generated).
#   scripts/pnr_ecp5.sh CONFIG [MODULE] [--freq MHz] [--seed N]     (MODULE default csgm_top)
#   -> build/pnr/CONFIG_MODULE/pnr.json, pnr.md, nextpnr.log
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ] || [ "${1#-}" != "$1" ]; then
  echo "usage: scripts/pnr_ecp5.sh CONFIG [MODULE] [--freq MHz] [--seed N]" >&2
  exit 2
fi
CONFIG=$1; shift
MODULE=csgm_top
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then MODULE=$1; shift; fi
scripts/install_fpga_tools.sh >/dev/null
if [ ! -f build/generated/csgm_configs.json ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
exec python3 scripts/fpga/pnr_ecp5.py --config "$CONFIG" --module "$MODULE" --out "build/pnr/${CONFIG}_${MODULE}" "$@"
