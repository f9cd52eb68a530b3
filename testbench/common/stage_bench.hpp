// A stage under test: the driver, one stream source on its input and one sink on its output, wired
// through lambdas; run() ticks until the expected number of output beats has arrived.
#pragma once

#include <functional>

#include "rtl_driver.hpp"
#include "stream.hpp"
#include "test_trace.hpp"

namespace csgm::rtl {

template <class Top, class In, class Out>
class StageBench {
 public:
  StageBench(std::function<void(Top&, bool, const In&)> put, std::function<bool(Top&)> ready,
             std::function<void(Top&, bool)> set_ready, std::function<bool(Top&, Out&)> get, uint64_t seed,
             const Stalls& stalls)
      : src([this, put](bool v, const In& b) { put(drv.top(), v, b); }, [this, ready] { return ready(drv.top()); },
            seed, stalls.idle),
        sink([this, set_ready](bool r) { set_ready(drv.top(), r); },
             [this, get](Out& b) { return get(drv.top(), b); }, seed + 1, stalls.backpressure) {
    drv.on_drive([this] {
      src.drive();
      sink.drive();
    });
    drv.on_sample([this] {
      src.sample();
      sink.sample();
    });
  }

  /// Tick until `n` beats have been received in total; false on timeout or RTL assertion.
  bool run_to(std::size_t n, uint64_t max_cycles = 5000000) {
    return drv.run_until([&] { return sink.received.size() >= n; }, max_cycles) && drv.error_count() == 0;
  }

  TestDriver<Top> drv;
  StreamSource<In> src;
  StreamSink<Out> sink;
};

}  // namespace csgm::rtl
