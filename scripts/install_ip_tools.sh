#!/usr/bin/env bash
# The IP-packaging and third-party test-bench tools from PyPI in a virtual environment under
# build/ip-venv (docs/integration.md): FuseSoC (with Edalize) for census_sgm.core and its
# FuseSoC.* tests, cocotb and cocotbext-axi for the Cocotb.* test.  Versions pinned.  Idempotent.
#   scripts/install_ip_tools.sh             -> build/ip-venv/bin/fusesoc, cocotb-config
#   CSGM_IP_VENV=DIR scripts/install_ip_tools.sh
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${CSGM_IP_VENV:-build/ip-venv}
PKGS=(fusesoc==2.4.7 edalize==0.6.8 cocotb==1.9.2 cocotbext-axi==0.1.24)
stamp="$VENV/.csgm_ip_tools"
if [ -x "$VENV/bin/fusesoc" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "${PKGS[*]}" ]; then
  echo "install_ip_tools: present in $VENV"
  exit 0
fi
if ! python3 -m venv --help >/dev/null 2>&1; then
  scripts/install_deps.sh python3-venv
fi
python3 -m venv "$VENV" || { scripts/install_deps.sh python3-venv && python3 -m venv "$VENV"; }
"$VENV/bin/pip" install -q --upgrade pip
"$VENV/bin/pip" install -q "${PKGS[@]}"
"$VENV/bin/fusesoc" --version
echo "${PKGS[*]}" > "$stamp"
echo "install_ip_tools: installed in $VENV (${PKGS[*]})"
