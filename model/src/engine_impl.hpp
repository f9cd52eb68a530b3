// ModelEngine for one configuration: packs a GreyPair into beats, runs csgm::pipeline, unpacks.
#pragma once

#include <chrono>
#include <stdexcept>

#include "csgm/engine.hpp"
#include "csgm/pipeline.hpp"

namespace csgm::detail {

template <class Cfg>
class ModelEngineImpl final : public Engine {
 public:
  ModelEngineImpl() : info_(ConfigInfo::of<Cfg>()), st_(new PipelineState<Cfg>()), streams_(new PipelineStreams<Cfg>()) {}
  const ConfigInfo& config() const override { return info_; }
  std::string kind() const override { return "model"; }

  FrameResult run(const GreyPair& p, const Runtime& rt) override {
    const size_t n = check_run_input(info_, p, rt);
    stream<PixelBeat>& in = in_;
    in.reserve(n);
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) {
        PixelBeat b;
        b.left = p.left[static_cast<size_t>(y) * p.width + x];
        b.right = p.right[static_cast<size_t>(y) * p.width + x];
        b.sof = x == 0 && y == 0;
        b.eol = x == p.width - 1;
        in.write(b);
      }
    stream<OutBeat>& out = out_;
    stream<DispTok>& unf = unf_;
    StageTimes times;
    auto t0 = std::chrono::steady_clock::now();
    pipeline<Cfg>(in, out, unf, rt, *st_, *streams_, &times);
    auto t1 = std::chrono::steady_clock::now();
    FrameResult r;
    r.total_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    for (int i = 0; i < kNumModelStages; ++i) r.stage_ms[i] = times.ms[i];
    r.framing_errors = Cfg::Cost == params::CostKind::Census ? st_->census.framing_errors : st_->cost_sad.framing_errors;
    r.disp.resize(n);
    r.unfilled.resize(n);
    r.conf.resize(n);
    for (size_t i = 0; i < n; ++i) {
      r.disp[i] = out.read().disp;
      const DispTok u = unf.read();
      r.unfilled[i] = u.word;
      r.conf[i] = u.conf;
    }
    if (!out.empty() || !unf.empty() || !in.empty()) throw std::logic_error("model streams not drained");
    return r;
  }

 private:
  ConfigInfo info_;
  std::unique_ptr<PipelineState<Cfg>> st_;
  std::unique_ptr<PipelineStreams<Cfg>> streams_;
  stream<PixelBeat> in_{"in"};
  stream<OutBeat> out_{"out"};
  stream<DispTok> unf_{"unfilled"};
};

}  // namespace csgm::detail
