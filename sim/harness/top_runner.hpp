// csgm_top in the Verilator harness: configuration handshake, AXI4-Stream source and sink with
// random stalls, frames queued as grey pairs, every output beat recorded with its cycle, the
// counters of the run in TopStats.  Used by the csgm "rtl" engine (sim/rtl) and by the pipeline
// tests; the AXI tests' runner shares the stream agents (axis_source, axis_sink).  Top is the
// Verilated class of csgm_top for the configuration Cfg.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "csgm/engine.hpp"
#include "csgm_pkg.hpp"
#include "rtl_driver.hpp"
#include "stream.hpp"

namespace csgm::rtl {

/// Status bits of csgm_top (csgm_pkg Err*, generated into csgm_pkg.hpp).
using rtl_pkg::TopError;
using rtl_pkg::kErrShortLine;
using rtl_pkg::kErrLongLine;
using rtl_pkg::kErrMissingSof;
using rtl_pkg::kErrEarlySof;
using rtl_pkg::kErrCfg;

struct AxisIn {
  uint8_t left = 0, right = 0;
  bool sof = false, eol = false;
};
struct AxisOut {
  uint16_t disp = 0, unfilled = 0;
  uint8_t conf = 0;
  bool sof = false, eol = false;
  uint64_t cycle = 0;
};

/// The beats of one well-formed frame.
inline std::vector<AxisIn> frame_beats(const GreyPair& p) {
  std::vector<AxisIn> v(static_cast<size_t>(p.width) * p.height);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i].left = p.left[i];
    v[i].right = p.right[i];
    v[i].sof = i == 0;
    v[i].eol = static_cast<int>(i % p.width) == p.width - 1;
  }
  return v;
}

/// The AXI4-Stream input agent on a top's s_axis_* ports (csgm_top, csgm_axi_top).
template <class Top>
StreamSource<AxisIn> axis_source(Driver<Top>& drv, uint64_t seed, double idle) {
  return StreamSource<AxisIn>(
      [&drv](bool v, const AxisIn& b) {
        drv->s_axis_tvalid = v;
        drv->s_axis_tdata = static_cast<uint16_t>(b.left | (b.right << 8));
        drv->s_axis_tuser = b.sof;
        drv->s_axis_tlast = b.eol;
      },
      [&drv] { return drv->s_axis_tready != 0; }, seed, idle);
}

/// The AXI4-Stream output agent on a top's m_axis_* ports: tdata the disparity, tuser {conf,
/// unfilled, sof}, every beat stamped with its cycle.
template <class Top>
StreamSink<AxisOut> axis_sink(Driver<Top>& drv, uint64_t seed, double backpressure) {
  return StreamSink<AxisOut>(
      [&drv](bool r) { drv->m_axis_tready = r; },
      [&drv](AxisOut& o) {
        o.disp = drv->m_axis_tdata;
        o.sof = drv->m_axis_tuser & 1;
        o.unfilled = static_cast<uint16_t>((drv->m_axis_tuser >> 1) & 0xFFFF);
        o.conf = static_cast<uint8_t>((drv->m_axis_tuser >> 17) & 0xFF);
        o.eol = drv->m_axis_tlast;
        o.cycle = drv.cycles();
        return drv->m_axis_tvalid != 0;
      },
      seed, backpressure);
}

/// Counters of a TopRunner since its construction (cycles are Driver::cycles() values).
struct TopStats {
  uint64_t in_beats = 0;             // accepted input beats
  uint64_t frames_done = 0;          // status_frame_done_o pulses
  uint64_t last_in_cycle = 0;        // cycle of the last accepted input beat
  std::vector<uint64_t> sof_cycles;  // cycle of every accepted tuser beat
  uint64_t stall_cycles_in = 0;      // input beat offered, tready low
  uint64_t idle_cycles_in = 0;       // random idle cycles the source inserted
  uint64_t stall_cycles_out = 0;     // output beat offered, tready held low by the sink
};

template <class Cfg, class Top>
class TopRunner {
 public:
  /// trace: FST file of the whole run ("" = none).
  TopRunner(uint64_t seed, const Stalls& stalls, const std::string& trace = "")
      : drv(trace), src(axis_source(drv, seed, stalls.idle)), sink(axis_sink(drv, seed + 1, stalls.backpressure)) {
    drv.on_drive([this] {
      src.drive();
      sink.drive();
      drv->status_clear_i = clear_;
      clear_ = false;
    });
    drv.on_sample([this] {
      if (drv->s_axis_tvalid && drv->s_axis_tready) {
        ++stats_.in_beats;
        stats_.last_in_cycle = drv.cycles();
        if (drv->s_axis_tuser) stats_.sof_cycles.push_back(drv.cycles());
      }
      src.sample();
      sink.sample();
      stats_.stall_cycles_in = src.stall_cycles();
      stats_.idle_cycles_in = src.idle_cycles();
      stats_.stall_cycles_out = sink.held_cycles();
      if (drv->status_frame_done_o) ++stats_.frames_done;
    });
    drv->cfg_valid_i = 0;
    drv->s_axis_tvalid = 0;
    drv->m_axis_tready = 0;
  }

  void reset(int cycles = 4) { drv.reset(cycles); }

  /// Load runtime values (waits for cfg_ready, then for the P2 table).  False if the core refused
  /// them (ErrCfg) or did not answer.  Clears the status bits first.
  bool configure(const Runtime& rt, uint64_t max_cycles = 50000000) {
    clear_ = true;
    drv.tick();
    // one cfg_<key>_i port per runtime key
#define CSGM_SET_CFG_PORT(k) drv->cfg_##k##_i = rt.k;
    CSGM_FOR_EACH_RUNTIME_KEY(CSGM_SET_CFG_PORT, CSGM_SET_CFG_PORT)
#undef CSGM_SET_CFG_PORT
    drv->cfg_valid_i = 1;
    bool taken = false;
    for (uint64_t i = 0; i < max_cycles && !taken; ++i) {
      drv->eval();
      taken = drv->cfg_ready_o != 0;
      drv.tick();
    }
    drv->cfg_valid_i = 0;
    if (!taken) return false;
    if (!drv.run_until([&] { return drv->status_busy_o == 0 && drv->cfg_ready_o != 0; }, 10000)) return false;
    return (drv->status_errors_o & kErrCfg) == 0;
  }

  void push(const std::vector<AxisIn>& beats) {
    for (const auto& b : beats) src.push(b);
  }
  void clear_status() { clear_ = true; }

  /// Tick until n output beats in total have arrived and the input queue is empty.
  bool run_to(size_t n, uint64_t max_cycles = 200000000) {
    return drv.run_until([&] { return out().size() >= n && src.empty(); }, max_cycles) && drv.error_count() == 0;
  }
  /// Tick until the core is idle (nothing in flight, input drained).
  bool run_idle(uint64_t max_cycles = 200000000) {
    const bool ok = drv.run_until([&] { return src.empty() && drv->status_busy_o == 0; }, max_cycles);
    drv.tick();  // the frame-done pulse follows the last beat by one cycle
    drv.tick();
    return ok && drv.error_count() == 0;
  }

  const std::vector<AxisOut>& out() const { return sink.received; }
  /// csgm_top's status bits (TopError).
  int errors() { return drv->status_errors_o; }
  const TopStats& stats() const { return stats_; }
  /// Clock cycles run so far.
  uint64_t cycles() const { return drv.cycles(); }
  /// True once an RTL assertion ($error) has fired.
  bool assertion_failed() const { return drv.error_count() != 0; }

  // the agents, for tests that drive the top cycle by cycle or change the stalls
  Driver<Top> drv;
  StreamSource<AxisIn> src;
  StreamSink<AxisOut> sink;

 private:
  TopStats stats_;
  bool clear_ = false;
};

}  // namespace csgm::rtl
