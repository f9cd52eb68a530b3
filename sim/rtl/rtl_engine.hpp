// The csgm "rtl" engine: one frame through the Verilated csgm_top of a configuration.  The csgm
// command compares every frame with the streaming model (sim/include/csgm/sim/verify.hpp) and fails
// on a difference; a library user compares FrameResult with make_model_engine(...)->run itself.
//
//   csgm::register_rtl_engine();                       // once, at start-up
//   auto e = csgm::make_engine("rtl", "small");        // a configuration of CSGM_RTL_CONFIGS
//   FrameResult r = e->run(pair, rt);                  // r.total_ms: the simulation's wall time
//
// Stats (FrameResult::stats): cycles_per_frame (first input beat to last output beat, so it includes
// the latency), cycles_per_pixel (cycles_per_frame / pixels), input_cycles_per_pixel (first to last
// input beat / pixels: the throughput, 1.0 without stalls), stall_cycles_in (tvalid high, tready low on the input), stall_cycles_out
// (tvalid high, tready low on the output), idle_cycles_in (random idle cycles inserted),
// latency_cycles (first input beat to first output beat), sideband_errors (output beats whose tuser
// or tlast is not where the frame's first pixel / line ends are), status_errors (csgm_top status
// bits), frames (frames run by this engine), sim_ms / sim_cycles / sim_cycles_per_s (Verilator
// speed).  total_ms is sim_ms; stage_ms stay 0 (the RTL has no per-stage times).
// Trace: RtlEngine::set_trace(path) or the environment variable CSGM_RTL_TRACE=FILE writes an FST
// waveform of every frame run (view with gtkwave FILE).  Random stalls: set_stalls(idle, backpressure)
// or CSGM_RTL_STALLS=IDLE,BACKPRESSURE (probabilities 0..1, e.g. 0.2,0.3); default none.
#pragma once

#include <memory>
#include <string>

#include "csgm/engine.hpp"

namespace csgm {

/// Registers the "rtl" engine kind with csgm::register_engine.  Idempotent.
void register_rtl_engine();

/// The object make_engine("rtl", ...) returns.  Its controls are Engine's: set_trace(path) (FST file
/// for the following runs, "" = none; replaces CSGM_RTL_TRACE), set_stalls(idle, backpressure)
/// (probabilities of an idle input cycle and of output backpressure in each cycle), set_progress.
class RtlEngine : public Engine {};

/// The configurations the rtl engine was built for (CSGM_RTL_CONFIGS), e.g. "small, default".
std::string rtl_engine_configs();

}  // namespace csgm
