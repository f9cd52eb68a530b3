// The check of every non-model engine against the streaming model (docs/cli.md "Verification"):
// run_frame (report.hpp) runs the model of the same configuration on the same frame and compares
// the three outputs on every pixel (final word, unfilled word, confidence), and collects the core's
// error counters (every engine stat whose name ends in "_errors", and framing_errors).  run, eval and
// compare print the first mismatches and exit with kExitMismatch (4) when a frame fails.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "csgm/engine.hpp"

namespace csgm::sim {

/// One output word where the engine and the model differ.
struct Mismatch {
  int x = 0, y = 0;
  std::string output;  // "final word", "unfilled word", "confidence"
  int engine = 0, model = 0;
};

struct Verification {
  static constexpr size_t kKept = 100;  // mismatches kept for run.json (the first, in raster order)
  bool checked = false;                 // false: the model engine itself (nothing to compare with)
  std::string engine;                   // kind of the engine checked
  long pixels = 0;
  long mismatches = 0;                  // words that differ (a pixel counts up to three times)
  long pixels_differing = 0;
  long per_output[3] = {0, 0, 0};       // final, unfilled, confidence
  std::vector<Mismatch> first;          // up to kKept
  std::vector<std::pair<std::string, double>> core_errors;  // non-zero *_errors stats, framing_errors
  double model_ms = 0;                  // the model's total_ms on this frame
  double model_stage_ms[kNumModelStages] = {};
  bool ok() const { return mismatches == 0 && core_errors.empty(); }
};

/// Compares an engine's frame with the model's.  The maps must be width*height.
Verification compare_with_model(const std::string& engine_kind, const FrameResult& engine, const FrameResult& model,
                                int width, int height);

/// The lines printed on stderr for a failed frame (without the "csgm: " prefix): a summary naming
/// the pair, then up to max_listed mismatches "x X, y Y, OUTPUT: engine E, model M", then the
/// core's error counters.
std::vector<std::string> verification_messages(const Verification& v, const std::string& pair, size_t max_listed = 10);

/// The "verification" object of run.json / eval.json / compare.json.
nlohmann::ordered_json verification_json(const Verification& v);

/// Prints verification_messages as "csgm: verification failed: ..." lines on stderr (not silenced
/// by --quiet).
void report_verification(const Verification& v, const std::string& pair);

/// Test builds only (testbench/cli/csgm_fault_main.cpp): a function applied to every non-model
/// engine's result before it is compared with the model, e.g. to flip one output bit.  Empty in
/// bin/csgm.
using EngineResultHook = std::function<void(const Engine&, FrameResult&, int width, int height)>;
void set_engine_result_hook(EngineResultHook hook);
const EngineResultHook& engine_result_hook();

}  // namespace csgm::sim
