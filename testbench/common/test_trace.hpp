// Waveforms of the RTL tests: with CSGM_TRACE=1 (csgm::test::trace_enabled()) every test writes
// "<Suite>.<Test>.fst" into its working folder.  TestDriver and TestTopRunner are the harness's
// Driver and TopRunner (sim/harness) with that trace as their default; the harness itself knows
// nothing of GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "csgm_test_env.hpp"
#include "rtl_driver.hpp"
#include "top_runner.hpp"

namespace csgm::rtl {

/// "<Suite>.<Test>.fst" of the running GoogleTest test ('/' replaced by '_'), or "" outside a test.
inline std::string test_trace_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "";
  std::string n = std::string(info->test_suite_name()) + "." + info->name() + ".fst";
  for (auto& c : n)
    if (c == '/') c = '_';
  return n;
}

/// Trace file for a test: test_trace_name() if CSGM_TRACE=1, else "".
inline std::string trace_file_from_env() { return csgm::test::trace_enabled() ? test_trace_name() : ""; }

template <class Top>
class TestDriver : public Driver<Top> {
 public:
  explicit TestDriver(const std::string& trace = trace_file_from_env()) : Driver<Top>(trace) {}
};

template <class Cfg, class Top>
class TestTopRunner : public TopRunner<Cfg, Top> {
 public:
  TestTopRunner(uint64_t seed, const Stalls& stalls, const std::string& trace = trace_file_from_env())
      : TopRunner<Cfg, Top>(seed, stalls, trace) {}
};

}  // namespace csgm::rtl
