// Stream agents for valid/ready interfaces: a source that honours ready (and can insert random idle
// cycles) and a sink that can apply random backpressure.  Both are driven by csgm::rtl::Driver:
// drive() before the edge, sample() just before the edge.  They reach the top's ports through small
// lambdas, so one agent serves every stage.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <vector>

namespace csgm::rtl {

/// Stall pattern of a test: idle cycles on the input, backpressure on the output, both or none.
struct Stalls {
  double idle = 0.0;          // probability that the source inserts an idle cycle before a beat
  double backpressure = 0.0;  // probability that the sink holds ready low in a cycle
  const char* name = "none";
};
inline const Stalls kNoStalls{0.0, 0.0, "NoStalls"};
inline const Stalls kRandomIdle{0.3, 0.0, "RandomIdle"};
inline const Stalls kBackpressure{0.0, 0.4, "Backpressure"};
inline const Stalls kBothStalls{0.3, 0.4, "Both"};

template <class Beat>
class StreamSource {
 public:
  /// put(valid, beat): drive the top's valid and data; ready(): the top's ready.
  StreamSource(std::function<void(bool, const Beat&)> put, std::function<bool()> ready, uint64_t seed,
               double idle_prob)
      : put_(std::move(put)), ready_(std::move(ready)), rng_(seed), idle_(idle_prob) {}

  void push(const Beat& b) { q_.push_back(b); }
  /// Forget every queued beat and the one being presented (e.g. after a reset of the DUT).
  void clear() {
    q_.clear();
    holding_ = false;
  }
  bool empty() const { return q_.empty() && !holding_; }
  std::size_t pending() const { return q_.size() + (holding_ ? 1 : 0); }
  uint64_t sent() const { return sent_; }
  uint64_t stall_cycles() const { return stall_; }  // valid high, ready low
  uint64_t idle_cycles() const { return idles_; }
  void set_idle(double p) { idle_ = p; }

  void drive() {
    if (!holding_ && !q_.empty()) {
      if (idle_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < idle_) {
        ++idles_;
      } else {
        cur_ = q_.front();
        q_.pop_front();
        holding_ = true;
      }
    }
    put_(holding_, cur_);
  }
  void sample() {
    if (!holding_) return;
    if (ready_()) {
      holding_ = false;
      ++sent_;
    } else {
      ++stall_;
    }
  }

 private:
  std::function<void(bool, const Beat&)> put_;
  std::function<bool()> ready_;
  std::mt19937_64 rng_;
  double idle_;
  std::deque<Beat> q_;
  Beat cur_{};
  bool holding_ = false;
  uint64_t sent_ = 0, stall_ = 0, idles_ = 0;
};

template <class Beat>
class StreamSink {
 public:
  /// set_ready(r): drive the top's ready; get(beat): true if the top's valid is high, with its data.
  StreamSink(std::function<void(bool)> set_ready, std::function<bool(Beat&)> get, uint64_t seed,
             double backpressure_prob)
      : set_ready_(std::move(set_ready)), get_(std::move(get)), rng_(seed), bp_(backpressure_prob) {}

  void drive() {
    ready_ = !(bp_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < bp_);
    set_ready_(ready_);
  }
  void sample() {
    Beat b{};
    const bool valid = get_(b);
    if (valid && ready_) {
      received.push_back(b);
      if (on_beat) on_beat(b);
    }
    if (valid && !ready_) ++held_;
  }
  uint64_t held_cycles() const { return held_; }  // valid high, ready low
  void set_backpressure(double p) { bp_ = p; }

  std::vector<Beat> received;
  std::function<void(const Beat&)> on_beat;

 private:
  std::function<void(bool)> set_ready_;
  std::function<bool(Beat&)> get_;
  std::mt19937_64 rng_;
  double bp_;
  bool ready_ = true;
  uint64_t held_ = 0;
};

}  // namespace csgm::rtl
