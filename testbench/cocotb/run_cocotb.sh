#!/usr/bin/env bash
# CTest Cocotb.small (testbench/cocotb/CMakeLists.txt): test_csgm_axi.py under cocotb + Verilator
# with cocotbext-axi's AXI4-Lite master and AXI4-Stream source / sink, on one real pair.
#   run_cocotb.sh VENV SOURCE_DIR GEN_DIR CSGM WORK LEFT RIGHT SCALE
# (toplevel csgm_cocotb_top.sv: csgm_axi_top inside a portless wrapper, see there)
# 1. `csgm run --config small --scale SCALE` writes the model's maps of LEFT/RIGHT (and the scaled
#    inputs) into WORK/model; 2. cocotb builds csgm_axi_top (small) in WORK/sim_build and runs the
#    test, which configures and streams that pair and compares every pixel.
# Exit 77 (SKIPPED) with the reason where the venv has no cocotb / cocotbext-axi or the pair is absent.
set -euo pipefail
[ $# -eq 8 ] || { echo "usage: run_cocotb.sh VENV SOURCE_DIR GEN_DIR CSGM WORK LEFT RIGHT SCALE" >&2; exit 2; }
venv=$1 src=$2 gen=$3 csgm=$4 work=$5 left=$6 right=$7 scale=$8
if [ ! -x "$venv/bin/cocotb-config" ] || ! "$venv/bin/python3" -c "import cocotbext.axi" 2>/dev/null; then
  echo "SKIPPED: no cocotb / cocotbext-axi in $venv (scripts/install_ip_tools.sh installs them from PyPI)"
  exit 77
fi
for f in "$left" "$right"; do
  [ -f "$f" ] || { echo "SKIPPED: pair image $f absent (../shared/datasets or CSGM_DATASETS_DIR)"; exit 77; }
done
export PATH="$venv/bin:$PATH"
mkdir -p "$work"
rm -rf "$work/model"
"$csgm" run --left "$left" --right "$right" --config small --scale "$scale" --out "$work/model" -q
sources=("$gen/small/csgm_params_pkg.sv")
for list in csgm_top.f csgm_axi_top.f; do
  while read -r line; do
    line=${line%%//*}
    line=$(echo "$line" | tr -d '[:space:]')
    [ -n "$line" ] && sources+=("$src/rtl/$line")
  done < "$src/rtl/$list"
done
sources+=("$src/testbench/cocotb/csgm_cocotb_top.sv")
if command -v ccache >/dev/null 2>&1; then export OBJCACHE=ccache; fi
rm -f "$work/results.xml"
export CSGM_COCOTB_MODEL_DIR="$work/model" CSGM_COCOTB_SEED=${CSGM_COCOTB_SEED:-1}
make -s -C "$work" -f "$(cocotb-config --makefiles)/Makefile.sim" SIM=verilator TOPLEVEL_LANG=verilog \
  TOPLEVEL=csgm_cocotb_top MODULE=test_csgm_axi PYTHONPATH="$src/testbench/cocotb" SIM_BUILD="$work/sim_build" \
  COCOTB_RESULTS_FILE="$work/results.xml" \
  VERILOG_SOURCES="${sources[*]}" \
  EXTRA_ARGS="-Wno-fatal $src/rtl/lint/csgm_pkg.vlt $src/rtl/regs/csgm_regs.vlt"
# cocotb's make does not fail on a failed test: the results file says
[ -f "$work/results.xml" ] || { echo "run_cocotb: no results.xml"; exit 1; }
if grep -q "<failure" "$work/results.xml" || ! grep -q "<testcase" "$work/results.xml"; then
  echo "run_cocotb: test failed (results.xml)"
  exit 1
fi
echo "run_cocotb: PASS"
