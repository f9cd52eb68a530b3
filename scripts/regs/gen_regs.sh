#!/usr/bin/env bash
# Generates everything that comes from rtl/regs/csgm_regs.rdl (the one register description of
# csgm_axi_top) with PeakRDL from PyPI, pinned below:
#   rtl/regs/generated/csgm_regs.sv, csgm_regs_pkg.sv   register block, AXI4-Lite slave (regblock)
#   sw/csgm_regs.h                                       C header: fields, masks, the register struct
#   docs/integration_regs.md                             the register table (peakrdl-markdown)
# The outputs are committed (users and CI without PyPI build them); `--check` regenerates into a
# temporary directory and fails on any difference (test RegsGenerated.NoDrift).
#
#   scripts/regs/gen_regs.sh [--venv DIR] [--install] [--check]
#     --venv DIR  the virtual environment (default build/rdl-venv)
#     --install   create the venv and install the pinned packages (needs PyPI), then generate
#     --check     compare instead of writing; exit 1 on drift, 77 when the venv is absent
#
# Post-processing (the only edits, applied identically every run; see docs/integration.md): the
# regblock's hwif and internal structs become `struct packed` and the `automatic` locals of its
# always_comb blocks become plain block locals, because Yosys 0.23 reads only packed structs and
# Icarus 11 rejects the lifetime qualifier.  Both are equivalent for this code (every member is a
# logic vector; every local is written before it is read in its block).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
venv=$root/build/rdl-venv
install=0
check=0
while [ $# -gt 0 ]; do
  case $1 in
    --venv) venv=$2; shift 2 ;;
    --install) install=1; shift ;;
    --check) check=1; shift ;;
    *) echo "gen_regs.sh: unknown argument '$1' (use --venv DIR, --install, --check)" >&2; exit 2 ;;
  esac
done
pkgs="peakrdl==1.5.0 peakrdl-regblock==1.3.1 peakrdl-cheader==1.1.0 peakrdl-markdown==1.0.3 systemrdl-compiler==1.33.0"
if [ $install = 1 ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q $pkgs
fi
peakrdl=$venv/bin/peakrdl
if [ ! -x "$peakrdl" ]; then
  echo "gen_regs.sh: PeakRDL not found in $venv (run scripts/regs/gen_regs.sh --install)" >&2
  [ $check = 1 ] && exit 77
  exit 1
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$root"   # relative paths: the generated files name rtl/regs/csgm_regs.rdl, not a checkout
rdl=rtl/regs/csgm_regs.rdl
"$peakrdl" regblock $rdl -o "$out/rtl" --cpuif axi4-lite-flat --default-reset rst_n \
  --err-if-bad-addr --err-if-bad-rw
"$peakrdl" c-header $rdl -o "$out/csgm_regs.h" --std gnu99
"$peakrdl" markdown $rdl -o "$out/integration_regs.md"
for f in "$out/rtl/csgm_regs.sv" "$out/rtl/csgm_regs_pkg.sv"; do
  sed -i 's/\bstruct {/struct packed {/g; s/^\(\s*\)automatic logic/\1logic/' "$f"
  sed -i "1i // generated from $rdl by scripts/regs/gen_regs.sh (PeakRDL-regblock 1.3.1, post-processed); do not edit" "$f"
done
sed -i "1i // generated from $rdl by scripts/regs/gen_regs.sh (PeakRDL-cheader 1.1.0); do not edit" "$out/csgm_regs.h"
sed -i "1i <!-- generated from $rdl by scripts/regs/gen_regs.sh (PeakRDL-markdown 1.0.3); do not edit -->" "$out/integration_regs.md"

pairs="rtl/csgm_regs.sv:rtl/regs/generated/csgm_regs.sv rtl/csgm_regs_pkg.sv:rtl/regs/generated/csgm_regs_pkg.sv csgm_regs.h:sw/csgm_regs.h integration_regs.md:docs/integration_regs.md"
status=0
for p in $pairs; do
  src=$out/${p%%:*}
  dst=$root/${p##*:}
  if [ $check = 1 ]; then
    if ! diff -u "$dst" "$src" > "$out/diff" 2>&1; then
      echo "gen_regs.sh: ${p##*:} differs from what $rdl generates (run scripts/regs/gen_regs.sh):" >&2
      head -40 "$out/diff" >&2
      status=1
    fi
  else
    mkdir -p "$(dirname "$dst")"
    cp "$src" "$dst"
  fi
done
[ $check = 1 ] && [ $status = 0 ] && echo "gen_regs.sh: generated files match $rdl"
exit $status
