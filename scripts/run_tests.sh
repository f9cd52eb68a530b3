#!/usr/bin/env bash
# README command 2 (and .ci/run): install dependencies, build, run every test, then the sanitizer
# job (scripts/run_sanitize.sh: AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/).
#   scripts/run_tests.sh [ctest arguments for the main build]
#   CSGM_SANITIZE_JOB=0 scripts/run_tests.sh     the main build and tests only
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
# current Yosys + nextpnr-ecp5 from PyPI for the PnrEcp5 tests (label fpga); they report SKIPPED
# where the tools cannot be installed
scripts/install_fpga_tools.sh || echo "run_tests: ECP5 tools not installed; PnrEcp5.* will be SKIPPED"
# FuseSoC, cocotb and cocotbext-axi from PyPI for FuseSoC.* and Cocotb.* (SKIPPED without them)
scripts/install_ip_tools.sh || echo "run_tests: IP tools not installed; FuseSoC.* and Cocotb.* will be SKIPPED"
# PeakRDL from PyPI for the register-map drift test RegsGenerated.NoDrift (SKIPPED without it)
if [ ! -x build/rdl-venv/bin/peakrdl ]; then
  scripts/regs/gen_regs.sh --install --check >/dev/null ||
    echo "run_tests: PeakRDL not installed or the register map drifted; RegsGenerated.NoDrift says which"
fi
JOBS=${CSGM_JOBS:-$(nproc)}
(cd build && ctest --output-on-failure -j"$JOBS" -LE full "$@")
case "${CSGM_SANITIZE_JOB:-1}" in
  1) scripts/run_sanitize.sh ;;
  0) echo "run_tests: sanitizer job skipped (CSGM_SANITIZE_JOB=0)" ;;
  *) echo "run_tests: CSGM_SANITIZE_JOB must be 0 or 1, got '${CSGM_SANITIZE_JOB}'" >&2; exit 2 ;;
esac
