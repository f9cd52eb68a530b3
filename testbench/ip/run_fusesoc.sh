#!/usr/bin/env bash
# CTest FuseSoC.<target> (testbench/ip/CMakeLists.txt): runs one target of census_sgm.core with the
# FuseSoC of the venv scripts/install_ip_tools.sh makes (build/ip-venv), in its own build root.
#   run_fusesoc.sh VENV SOURCE_DIR BUILD_ROOT TARGET
# Exit 77 (SKIPPED) with the reason when that venv has no fusesoc; otherwise fusesoc's exit status.
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: run_fusesoc.sh VENV SOURCE_DIR BUILD_ROOT TARGET" >&2; exit 2; }
venv=$1 src=$2 root=$3 target=$4
if [ ! -x "$venv/bin/fusesoc" ]; then
  echo "SKIPPED: no fusesoc in $venv (scripts/install_ip_tools.sh installs it from PyPI)"
  exit 77
fi
# the generator runs under `python3` from PATH: the venv's (PyYAML, Python >= 3.11)
export PATH="$venv/bin:$PATH"
# the Verilated C++ of the sim targets through ccache where there is one
if command -v ccache >/dev/null 2>&1; then export OBJCACHE=ccache; fi
rm -rf "$root"
cd "$src"
exec fusesoc --cores-root "$src" run --build-root "$root" --target "$target" census-sgm:ip:csgm_axi_top
