#!/usr/bin/env bash
# Install what census-sgm needs on Debian 12 (apt-get only).  Idempotent; skips when all present.
# Extra packages for one job can be named: scripts/install_deps.sh clang  (scripts/run_fuzz.sh)
set -euo pipefail
PKGS=(build-essential cmake python3 git pkg-config
      libopencv-dev opencv-doc libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
      libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev
      verilator yosys iverilog tcl8.6 clang "$@")
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
