// csgm_axi_top under test: the AXI4-Lite master model, the AXI4-Stream source and sink of the
// harness (axis_source / axis_sink of sim/harness/top_runner.hpp: random idle cycles and
// backpressure), the interrupt line watched, and the C driver (sw/csgm_driver.c) bound to the
// master through its register-access functions.
#pragma once

#include <cstdint>
#include <vector>

#include "axil_master.hpp"
#include "csgm_driver.h"
#include "test_trace.hpp"
#include "top_runner.hpp"

namespace csgm::rtl {

template <class Top>
class AxiRunner {
 public:
  AxiRunner(uint64_t seed, const Stalls& stalls, double axil_wait)
      : drv(trace_file_from_env()),
        axil(drv, seed + 7, axil_wait),
        src(axis_source(drv, seed, stalls.idle)),
        sink(axis_sink(drv, seed + 1, stalls.backpressure)) {
    drv.on_drive([this] {
      src.drive();
      sink.drive();
    });
    drv.on_sample([this] {
      if (drv->s_axis_tvalid && drv->s_axis_tready && drv->s_axis_tuser) sof_cycles.push_back(drv.cycles());
      if (drv->s_axis_tvalid && drv->s_axis_tuser && !drv->s_axis_tready) ++sof_held_cycles;
      src.sample();
      sink.sample();
      if (drv->irq_o && !irq_prev_) ++irq_edges;
      irq_prev_ = drv->irq_o != 0;
    });
    drv->s_axis_tvalid = 0;
    drv->m_axis_tready = 0;
  }

  void reset() {
    drv.reset();
    axil_bad_resp = 0;
  }
  /// csgm_init through the master; the driver is then ready for the tests.
  int init() { return csgm_init(&dev, &AxiRunner::rd, &AxiRunner::wr, this); }

  void push(const std::vector<AxisIn>& beats) {
    for (const auto& b : beats) src.push(b);
  }
  void tick(int n) {
    for (int i = 0; i < n; ++i) drv.tick();
  }
  uint32_t read(uint32_t off) { return rd(this, off); }
  void write(uint32_t off, uint32_t v) { wr(this, off, v); }

  const std::vector<AxisOut>& out() const { return sink.received; }

  Driver<Top> drv;
  AxilMaster<Top> axil;
  StreamSource<AxisIn> src;
  StreamSink<AxisOut> sink;
  csgm_dev dev{};
  std::vector<uint64_t> sof_cycles;  // cycle of every accepted start-of-frame beat
  uint64_t sof_held_cycles = 0;      // cycles a start-of-frame beat waited (tready low)
  uint64_t irq_edges = 0;            // rising edges of irq_o
  uint64_t axil_bad_resp = 0;        // responses other than OKAY to the driver's accesses

 private:
  static uint32_t rd(void* ctx, uint32_t off) {
    auto* r = static_cast<AxiRunner*>(ctx);
    int resp = 0;
    const uint32_t v = r->axil.read(off, &resp);
    if (resp != 0) ++r->axil_bad_resp;
    return v;
  }
  static void wr(void* ctx, uint32_t off, uint32_t v) {
    auto* r = static_cast<AxiRunner*>(ctx);
    if (r->axil.write(off, v) != 0) ++r->axil_bad_resp;
  }
  bool irq_prev_ = false;
};

/// The driver's configuration from the model's runtime values.
// the C driver's status bits (sw/csgm_driver.h, plain C, written by hand) are csgm_pkg's Err*
static_assert(CSGM_ERR_SHORT_LINE == unsigned(rtl_pkg::kErrShortLine), "csgm_driver.h CSGM_ERR_SHORT_LINE");
static_assert(CSGM_ERR_LONG_LINE == unsigned(rtl_pkg::kErrLongLine), "csgm_driver.h CSGM_ERR_LONG_LINE");
static_assert(CSGM_ERR_NO_SOF == unsigned(rtl_pkg::kErrMissingSof), "csgm_driver.h CSGM_ERR_NO_SOF");
static_assert(CSGM_ERR_EARLY_SOF == unsigned(rtl_pkg::kErrEarlySof), "csgm_driver.h CSGM_ERR_EARLY_SOF");
static_assert(CSGM_ERR_CFG == unsigned(rtl_pkg::kErrCfg), "csgm_driver.h CSGM_ERR_CFG");

inline csgm_config to_driver(const csgm::Runtime& rt) {
  csgm_config c{};
#define CSGM_TO_DRIVER_INT(k) c.k = static_cast<uint32_t>(rt.k);
#define CSGM_TO_DRIVER_BOOL(k) c.k = rt.k;
  CSGM_FOR_EACH_RUNTIME_KEY(CSGM_TO_DRIVER_INT, CSGM_TO_DRIVER_BOOL)
#undef CSGM_TO_DRIVER_INT
#undef CSGM_TO_DRIVER_BOOL
  return c;
}

}  // namespace csgm::rtl
