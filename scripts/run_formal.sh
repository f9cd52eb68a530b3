#!/usr/bin/env bash
# Bounded proofs of the stream glue (docs/formal.md): configures build/ if needed (the generated
# parameter packages), then runs testbench/formal/run_formal.py with the given options, e.g.
#   scripts/run_formal.sh                        # framer, output stage, protocol checker, with covers
#   scripts/run_formal.sh --selftest             # plus every mutation of mutations.txt
#   scripts/run_formal.sh --jobs framer --depth 60
#   scripts/run_formal.sh --engine smtbmc --jobs framer --only P_cstream   # yosys-smtbmc + z3
# Needs yosys (with yosys-abc) and, for --engine smtbmc, z3: scripts/install_deps.sh installs them.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${CSGM_BUILD_DIR:-$here/build}
if [ ! -f "$build/generated/small/csgm_params_pkg.sv" ]; then
  mkdir -p "$build/generated"
  python3 "$here/scripts/params/gen_params.py" --toml "$here/scripts/params/csgm_params.toml" \
          --out "$build/generated"
fi
exec python3 "$here/testbench/formal/run_formal.py" --gen-dir "$build/generated" \
     --out "$build/formal" "$@"
