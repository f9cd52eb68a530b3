// Whole-frame entry point for the command line and the tests.  An Engine runs one frame of one
// configuration: the streaming model ("model", here), the Verilated RTL ("rtl", rtl/ + sim/) or the
// HLS top in C simulation ("hls", hls/).  Engines are chosen by name at run time.  Not kernel code.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "csgm/runtime.hpp"

namespace csgm {

inline constexpr int kNumModelStages = 8;

/// A grey stereo pair, row-major, width*height bytes each.
struct GreyPair {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> left;
  std::vector<uint8_t> right;
};

/// What one frame produces.  All maps are width*height, row-major.
struct FrameResult {
  std::vector<uint16_t> disp;      // final words (docs/fixed_point.md s11)
  std::vector<uint16_t> unfilled;  // words before the invalid fill
  std::vector<uint16_t> conf;      // WTA confidence 0..255
  double stage_ms[kNumModelStages] = {};
  double total_ms = 0;
  int framing_errors = 0;
  /// Engine-specific figures written to run.json (e.g. the RTL's cycles_per_frame, stall cycles,
  /// latency, mismatches against the model).
  std::map<std::string, double> stats;
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual const ConfigInfo& config() const = 0;
  /// "model", "rtl", "hls"
  virtual std::string kind() const = 0;
  /// rt must be valid for the configuration (validate()); throws std::invalid_argument otherwise.
  virtual FrameResult run(const GreyPair& pair, const Runtime& rt) = 0;
  /// Waveform of the following runs into an FST file ("" = none).  false: this engine has none
  /// (only the RTL engine writes traces).
  virtual bool set_trace(const std::string& path) { return path.empty(); }
  /// Random idle input cycles and output backpressure (probabilities 0..1).  false: not a cycle
  /// simulation.
  virtual bool set_stalls(double idle, double backpressure) { return idle == 0 && backpressure == 0; }
  /// Called during long runs with the fraction of the frame done (0..1); may be empty.
  virtual void set_progress(std::function<void(double)> cb) { progress_ = std::move(cb); }
  /// Model stage names in pipeline order.
  static const char* stage_name(int i);

 protected:
  std::function<void(double)> progress_;
};

/// The checks every engine's run() makes first: rt valid for the configuration (validate()), the
/// images of the size rt gives.  Throws std::invalid_argument; returns the pixel count.
inline size_t check_run_input(const ConfigInfo& cfg, const GreyPair& p, const Runtime& rt) {
  const std::string err = validate(cfg, rt);
  if (!err.empty()) throw std::invalid_argument(err);
  if (rt.width != p.width || rt.height != p.height)
    throw std::invalid_argument("runtime width/height differ from the image size");
  const size_t n = static_cast<size_t>(p.width) * p.height;
  if (p.left.size() != n || p.right.size() != n) throw std::invalid_argument("image buffers do not match width*height");
  return n;
}

/// The streaming model of a configuration; nullptr if there is no such configuration.
std::unique_ptr<Engine> make_model_engine(const std::string& config_name);

/// Registry of engine kinds: "model" is always there; the RTL and HLS libraries register theirs
/// from register_rtl_engine() / register_hls_engine(), which the command calls at start-up
/// (csgm::register_builtin_engines).  make_engine returns nullptr for an unknown kind or configuration.
using EngineFactory = std::function<std::unique_ptr<Engine>(const std::string& config_name)>;
void register_engine(const std::string& kind, EngineFactory f);
std::unique_ptr<Engine> make_engine(const std::string& kind, const std::string& config_name);
std::vector<std::string> engine_kinds();

}  // namespace csgm
