#!/usr/bin/env bash
# libFuzzer campaign (docs/reliability.md): builds the fuzz targets with clang into build-fuzz/
# (-DCSGM_FUZZ=ON: libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer), then runs each target
# for SECONDS seconds (default 300) from a copy of its stored corpus testbench/fuzz/corpus/<target>.
#   scripts/run_fuzz.sh [SECONDS] [config|model ...]
# Writes fuzz-out/<target>/{corpus/,artifacts/,fuzz.log}; the last lines of each log (libFuzzer's
# -print_final_stats) give the executions run.  A crash, leak, sanitizer report or timeout leaves
# its input in artifacts/ and makes the script exit non-zero.  Interesting new inputs worth keeping
# as regression tests go into testbench/fuzz/corpus/<target>/ (CTest FuzzReplay.<target> replays
# them in every build).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-300}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(config model)
case "$SECONDS_PER_TARGET" in
  ''|*[!0-9]*) echo "run_fuzz.sh: SECONDS must be a whole number, got '$SECONDS_PER_TARGET'" >&2; exit 2 ;;
esac
for t in "${TARGETS[@]}"; do
  case "$t" in
    config|model) ;;
    *) echo "run_fuzz.sh: unknown target '$t' (config, model)" >&2; exit 2 ;;
  esac
done
scripts/install_deps.sh clang
JOBS=${CSGM_JOBS:-$(nproc)}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSGM_FUZZ=ON \
  -DCSGM_BUILD_RTL=OFF -DCSGM_MODEL_CONFIGS="small;default;d128" -DCSGM_HLS_TB_CONFIGS=small \
  -DCSGM_HLS_ENGINE_CONFIGS=small >/dev/null
cmake --build build-fuzz -j"$JOBS" --target "${TARGETS[@]/#/csgm_fuzz_}"
status=0
for t in "${TARGETS[@]}"; do
  out=fuzz-out/$t
  mkdir -p "$out/corpus" "$out/artifacts"
  cp -n testbench/fuzz/corpus/"$t"/* "$out/corpus/" 2>/dev/null || true
  echo "fuzz $t: ${SECONDS_PER_TARGET} s, corpus $out/corpus, log $out/fuzz.log"
  if ! build-fuzz/bin/csgm_fuzz_"$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$out/artifacts/" "$out/corpus" >"$out/fuzz.log" 2>&1; then
    echo "fuzz $t: FAILED, see $out/fuzz.log and $out/artifacts/" >&2
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb" "$out/fuzz.log" | sed "s/^/  $t /" || true
done
exit $status
