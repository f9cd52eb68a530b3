// Verilator harness (product code, used by the csgm "rtl" engine and by the RTL tests): owns the
// VerilatedContext, the model of one Verilated top, its clock and reset and, given a file name, an
// FST trace (the tests name it after the running test: testbench/common/test_trace.hpp).  Every
// cycle has two phases:
//   drive  - before the rising edge, agents set the top's inputs (valid, data, ready);
//   sample - after the inputs have settled and just before the edge, agents record what the edge
//            will do (a handshake happens at the edge where valid && ready).
// Then the clock rises and the registers update.  Tops use clk_i and an active-low rst_ni.
#pragma once

#include <verilated.h>
#include <verilated_fst_c.h>
#if defined(CSGM_VL_COVERAGE)
#include <unistd.h>

#include <atomic>
#include <cstdlib>

#include <verilated_cov.h>
#endif

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace csgm::rtl {

template <class Top>
class Driver {
 public:
  /// trace: FST file to write ("" = none).
  explicit Driver(const std::string& trace = "") : ctx_(new VerilatedContext) {
    ctx_->randReset(0);
    ctx_->fatalOnError(false);  // assertion failures are counted and reported, not abort()
#if defined(CSGM_VL_THREADS) && CSGM_VL_THREADS > 1
    ctx_->threads(CSGM_VL_THREADS);  // models Verilated with --threads N (CSGM_VERILATOR_THREADS)
#endif
    top_.reset(new Top(ctx_.get(), "top"));
    if (!trace.empty()) {
      ctx_->traceEverOn(true);
      tfp_.reset(new VerilatedFstC);
      top_->trace(tfp_.get(), 99);
      tfp_->open(trace.c_str());
      trace_file_ = trace;
    }
    top_->clk_i = 0;
    top_->rst_ni = 0;
    top_->eval();
  }
  ~Driver() {
    // Verilator's scope bookkeeping on destruction goes through the thread's current context:
    // make it ours, so drivers can be destroyed in any order
    Verilated::threadContextp(ctx_.get());
    if (tfp_) tfp_->close();
    top_->final();
    write_coverage();
    top_.reset();
  }
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  Top& top() { return *top_; }
  Top* operator->() { return top_.get(); }
  VerilatedContext& context() { return *ctx_; }
  const std::string& trace_file() const { return trace_file_; }

  /// Agents: drive() before the edge, sample() with settled inputs just before the edge.
  void on_drive(std::function<void()> f) { drive_.push_back(std::move(f)); }
  void on_sample(std::function<void()> f) { sample_.push_back(std::move(f)); }

  /// Hold rst_ni low for `cycles` cycles (agents keep running, so sources see ready low).
  void reset(int cycles = 4) {
    top_->rst_ni = 0;
    for (int i = 0; i < cycles; ++i) tick();
    top_->rst_ni = 1;
  }

  /// One clock cycle.
  void tick() {
    for (auto& f : drive_) f();
    top_->eval();
    for (auto& f : sample_) f();
    dump();
    ctx_->timeInc(1);
    top_->clk_i = 1;
    top_->eval();
    dump();
    ctx_->timeInc(1);
    top_->clk_i = 0;
    top_->eval();
    ++cycles_;
  }

  /// Tick until done() is true (checked before each cycle); false if max_cycles ran out first.
  bool run_until(const std::function<bool()>& done, uint64_t max_cycles) {
    for (uint64_t i = 0; i < max_cycles; ++i) {
      if (done()) return true;
      tick();
      if (error_count() > 0) return false;
    }
    return done();
  }

  uint64_t cycles() const { return cycles_; }
  /// Number of $error / failed assertions seen so far.
  uint64_t error_count() const { return ctx_->gotError() ? 1 : 0; }

  /// Coverage builds (CSGM_RTL_COVERAGE=ON, scripts/coverage.sh): the model's line and toggle
  /// counters into $CSGM_COVERAGE_DIR/coverage_<pid>_<n>.dat (nothing when the variable is unset),
  /// then zeroed.  Called when the driver goes away, while the model still exists.
  void write_coverage() {
#if defined(CSGM_VL_COVERAGE)
    const char* dir = std::getenv("CSGM_COVERAGE_DIR");
    if (!dir || !*dir) return;
    static std::atomic<int> n{0};
    const std::string f = std::string(dir) + "/coverage_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".dat";
    ctx_->coveragep()->write(f.c_str());
    ctx_->coveragep()->zero();
#endif
  }

 private:
  void dump() {
    if (tfp_) tfp_->dump(ctx_->time());
  }
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<VerilatedFstC> tfp_;
  std::string trace_file_;
  std::vector<std::function<void()>> drive_, sample_;
  uint64_t cycles_ = 0;
};

}  // namespace csgm::rtl
