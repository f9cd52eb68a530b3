#!/usr/bin/env bash
# Configure and build into build/ (Release).  Used by both README commands.
#   scripts/build.sh                       everything (tests, Verilated test libraries, benchmark)
#   scripts/build.sh --target csgm         one target and what it links (README command 1)
#   scripts/build.sh [--target T]... [cmake configure arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${CSGM_JOBS:-$(nproc)}
targets=()
while [ $# -gt 0 ] && [ "$1" = "--target" ]; do
  if [ $# -lt 2 ]; then echo "build.sh: --target needs a target name" >&2; exit 2; fi
  targets+=(--target "$2")
  shift 2
done
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$JOBS" "${targets[@]}"
