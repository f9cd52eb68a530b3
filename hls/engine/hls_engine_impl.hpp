// HlsEngineImpl<Cfg>: packs a GreyPair into AXI4-Stream beats, runs csgm::hls_top::top<Cfg> (the
// DATAFLOW region of the HLS top, C simulation) and unpacks m_axis (disparity words) and
// m_axis_aux (unfilled words, confidence).  The top keeps its stage state in static instances (one
// per configuration), so frames of one configuration are serialised by a mutex.  Compiled with the
// vendor's types where hls/CMakeLists.txt finds ap_int.h (csgm::vendor::..., docs/hls.md "Type
// modes"), else with the native ones.
#pragma once

#include <chrono>
#include <mutex>
#include <stdexcept>

#include "csgm/engine.hpp"
#include "csgm_top.hpp"

namespace csgm {
namespace detail {

template <class Cfg>
class HlsEngineImpl final : public Engine {
 public:
  HlsEngineImpl() : info_(ConfigInfo::of<Cfg>()) {}
  const ConfigInfo& config() const override { return info_; }
  std::string kind() const override { return "hls"; }

  FrameResult run(const GreyPair& p, const Runtime& rt) override {
    const size_t n = check_run_input(info_, p, rt);
    stream<AxisPair> s_axis("s_axis");
    stream<AxisDisp> m_axis("m_axis");
    stream<AxisAux> m_aux("m_axis_aux");
#if !CSGM_HLS
    s_axis.reserve(n);  // the native C-simulation stream only
#endif
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) {
        const size_t i = static_cast<size_t>(y) * p.width + x;
        s_axis.write(pack_pair(p.left[i], p.right[i], x == 0 && y == 0, x == p.width - 1));
      }
    FrameResult r;
    {
      std::lock_guard<std::mutex> lock(frame_mutex());
      const auto t0 = std::chrono::steady_clock::now();
      hls_top::top<Cfg>(s_axis, m_axis, m_aux, rt, true);
      r.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    r.disp.resize(n);
    r.unfilled.resize(n);
    r.conf.resize(n);
    long sideband_errors = 0;
    for (size_t i = 0; i < n; ++i) {
      if (m_axis.empty() || m_aux.empty()) throw std::logic_error("hls top: fewer output beats than pixels");
      const AxisDisp b = m_axis.read();
      const AxisAux a = m_aux.read();
      const bool sof = i == 0, eol = i % p.width == static_cast<size_t>(p.width - 1);
      sideband_errors += ((b.user != 0) != sof) + ((b.last != 0) != eol) + ((a.user != 0) != sof) + ((a.last != 0) != eol);
      r.disp[i] = static_cast<uint16_t>(b.data);
      r.unfilled[i] = static_cast<uint16_t>(aux_word(a));
      r.conf[i] = static_cast<uint16_t>(aux_conf(a));
    }
    if (!m_axis.empty() || !m_aux.empty() || !s_axis.empty()) throw std::logic_error("hls top: streams not drained");
    // the top's input adapter passes TUSER/TLAST on and the census stage checks them; the beats are
    // formed here, so the input framing is right by construction
    r.framing_errors = 0;
    r.stats["out_sideband_errors"] = static_cast<double>(sideband_errors);
    r.stats["c_simulation"] = 1;
    r.stats["vendor_types"] = CSGM_HLS;  // 1: ap_uint / hls::stream (csgm::vendor::), 0: native
    return r;
  }

 private:
  static std::mutex& frame_mutex() {
    static std::mutex m;
    return m;
  }
  ConfigInfo info_;
};

}  // namespace detail
}  // namespace csgm
