// RtlEngine for one configuration: the Verilated csgm_top of that configuration driven through
// the harness sim/harness/top_runner.hpp.  The comparison with the model is the caller's (csgm:
// run_frame, sim/include/csgm/sim/verify.hpp).
#pragma once

#include <chrono>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "rtl_engine.hpp"
#include "top_runner.hpp"

namespace csgm::detail {

template <class Cfg, class Top>
class RtlEngineImpl final : public RtlEngine {
 public:
  RtlEngineImpl() : info_(ConfigInfo::of<Cfg>()) {
    if (const char* t = std::getenv("CSGM_RTL_TRACE")) trace_ = t;
    if (const char* s = std::getenv("CSGM_RTL_STALLS")) {
      char* end = nullptr;
      stalls_.idle = std::strtod(s, &end);
      if (end && *end == ',') stalls_.backpressure = std::strtod(end + 1, nullptr);
    }
  }
  const ConfigInfo& config() const override { return info_; }
  std::string kind() const override { return "rtl"; }
  bool set_trace(const std::string& path) override {
    trace_ = path;
    runner_.reset();  // the next run opens the new file
    return true;
  }
  bool set_stalls(double idle, double backpressure) override {
    stalls_.idle = idle;
    stalls_.backpressure = backpressure;
    runner_.reset();
    return true;
  }

  FrameResult run(const GreyPair& p, const Runtime& rt) override {
    const size_t n = check_run_input(info_, p, rt);
    if (!runner_) {
      runner_ = std::make_unique<rtl::TopRunner<Cfg, Top>>(seed_, stalls_, trace_);
      runner_->reset();
    }
    auto& r = *runner_;
    if (!r.configure(rt)) throw std::runtime_error("rtl engine: csgm_top refused the runtime values");
    const size_t out0 = r.out().size();
    const rtl::TopStats s0 = r.stats();
    const uint64_t c0 = r.cycles();
    const auto w0 = std::chrono::steady_clock::now();
    r.push(rtl::frame_beats(p));
    // run in slices so long frames can report progress
    constexpr uint64_t kSlice = 1 << 16, kMaxCycles = 200000000;
    for (uint64_t spent = 0;; spent += kSlice) {
      if (r.run_to(out0 + n, kSlice)) break;
      if (r.assertion_failed()) throw std::runtime_error("rtl engine: RTL assertion failed (see stderr)");
      if (spent + kSlice >= kMaxCycles) throw std::runtime_error("rtl engine: timeout: the frame did not come out");
      if (progress_) progress_(static_cast<double>(r.out().size() - out0) / static_cast<double>(n));
    }
    r.run_idle(100000);
    const double sim_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
    const uint64_t sim_cycles = r.cycles() - c0;
    const rtl::TopStats& s1 = r.stats();
    FrameResult res;
    res.disp.resize(n);
    res.unfilled.resize(n);
    res.conf.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const auto& o = r.out()[out0 + i];
      res.disp[i] = o.disp;
      res.unfilled[i] = o.unfilled;
      res.conf[i] = o.conf;
    }
    // the sideband of every output beat: tuser on the first pixel, tlast at the end of each line
    long sideband_errors = 0;
    for (size_t i = 0; i < n; ++i) {
      const auto& o = r.out()[out0 + i];
      sideband_errors += (o.sof != (i == 0)) + (o.eol != (static_cast<int>(i % p.width) == p.width - 1));
    }
    const size_t sof0 = s0.sof_cycles.size();
    const uint64_t t_in = s1.sof_cycles.size() > sof0 ? s1.sof_cycles[sof0] : 0;
    const uint64_t t_first = r.out()[out0].cycle, t_last = r.out()[out0 + n - 1].cycle;
    res.stats["cycles_per_frame"] = static_cast<double>(t_last - t_in + 1);
    res.stats["cycles_per_pixel"] = static_cast<double>(t_last - t_in + 1) / static_cast<double>(n);
    res.stats["latency_cycles"] = static_cast<double>(t_first - t_in);
    // the throughput: cycles per accepted input pixel, first to last input beat of the frame
    res.stats["input_cycles_per_pixel"] = static_cast<double>(s1.last_in_cycle - t_in + 1) / static_cast<double>(n);
    res.stats["stall_cycles_in"] = static_cast<double>(s1.stall_cycles_in - s0.stall_cycles_in);
    res.stats["idle_cycles_in"] = static_cast<double>(s1.idle_cycles_in - s0.idle_cycles_in);
    res.stats["stall_cycles_out"] = static_cast<double>(s1.stall_cycles_out - s0.stall_cycles_out);
    res.stats["sideband_errors"] = static_cast<double>(sideband_errors);
    res.stats["status_errors"] = static_cast<double>(r.errors());
    res.stats["frames"] = static_cast<double>(++frames_);
    // Verilator simulation speed: wall time of the simulated cycles of this frame (the frame and
    // the drain until the core is idle), threads as built (CSGM_VERILATOR_THREADS)
    res.stats["sim_ms"] = sim_ms;
    res.stats["sim_cycles"] = static_cast<double>(sim_cycles);
    res.stats["sim_cycles_per_s"] = sim_ms > 0 ? static_cast<double>(sim_cycles) / (sim_ms / 1000.0) : 0.0;
#if defined(CSGM_VL_THREADS)
    res.stats["sim_threads"] = CSGM_VL_THREADS;
#endif
    res.framing_errors = r.errors() & (rtl::kErrShortLine | rtl::kErrLongLine | rtl::kErrMissingSof | rtl::kErrEarlySof) ? 1 : 0;
    // the RTL's own time: the Verilator simulation of this frame (no per-stage times; the model's
    // times are under "verification" in run.json)
    res.total_ms = sim_ms;
    return res;
  }

 private:
  ConfigInfo info_;
  std::unique_ptr<rtl::TopRunner<Cfg, Top>> runner_;
  std::string trace_;
  rtl::Stalls stalls_{0.0, 0.0, "engine"};
  uint64_t seed_ = 20261214;
  long frames_ = 0;
};

}  // namespace csgm::detail
