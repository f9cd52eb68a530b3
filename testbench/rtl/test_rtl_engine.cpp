// RtlEngine: the csgm "rtl" engine (sim/rtl) through the engine registry: bit-exact result and
// stats on a random pair, a mismatch count the command can rely on, and the FST trace.
#include <gtest/gtest.h>

#include <filesystem>

#include "csgm_test_env.hpp"
#include "model_frames.hpp"
#include "rtl_engine.hpp"
#include "test_images.hpp"

namespace {

using namespace csgm::rtl;
using Cfg = csgm::params::Small;

TEST(RtlEngine, RegisteredAndBitExact) {
  csgm::register_rtl_engine();
  const auto kinds = csgm::engine_kinds();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "rtl"), kinds.end());
  auto e = csgm::make_engine("rtl", "small");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), "rtl");
  EXPECT_EQ(csgm::make_engine("rtl", "no-such-config"), nullptr);
  const uint64_t seed = csgm::test::seed();
  for (int f = 0; f < 2; ++f) {
    const auto p = random_pair(41, 23, Cfg::MaxDisp, seed + f);
    csgm::Runtime rt = default_runtime<Cfg>(p.width, p.height);
    rt.median = f == 0;
    const auto r = e->run(p, rt);
    const auto m = csgm::make_engine("model", "small")->run(p, rt);
    EXPECT_EQ(r.disp, m.disp);
    EXPECT_EQ(r.unfilled, m.unfilled);
    EXPECT_EQ(r.conf, m.conf);
    EXPECT_EQ(r.stats.at("sideband_errors"), 0);
    EXPECT_EQ(r.stats.at("status_errors"), 0);
    EXPECT_GT(r.stats.at("cycles_per_frame"), p.width * p.height);
    EXPECT_GE(r.stats.at("cycles_per_pixel"), 1.0);
    EXPECT_DOUBLE_EQ(r.stats.at("input_cycles_per_pixel"), 1.0);  // no stalls: one pixel per clock
    EXPECT_GT(r.stats.at("latency_cycles"), 0);
    EXPECT_EQ(r.stats.at("frames"), f + 1);
    EXPECT_EQ(r.stats.count("stall_cycles_in"), 1u);
    EXPECT_EQ(r.stats.count("stall_cycles_out"), 1u);
  }
}

TEST(RtlEngine, StallsAndTrace) {
  csgm::register_rtl_engine();
  auto e = csgm::make_engine("rtl", "small");
  auto* re = dynamic_cast<csgm::RtlEngine*>(e.get());
  ASSERT_NE(re, nullptr);
  const std::string fst = "RtlEngine.StallsAndTrace.fst";
  std::filesystem::remove(fst);
  re->set_trace(fst);
  re->set_stalls(0.3, 0.3);
  const auto p = random_pair(17, 9, Cfg::MaxDisp, csgm::test::seed());
  const auto r = e->run(p, default_runtime<Cfg>(p.width, p.height));
  EXPECT_EQ(r.stats.at("sideband_errors"), 0);
  EXPECT_EQ(r.stats.at("status_errors"), 0);
  EXPECT_GT(r.stats.at("stall_cycles_out") + r.stats.at("idle_cycles_in"), 0);
  re->set_trace("");  // closes the file
  ASSERT_TRUE(std::filesystem::exists(fst));
  EXPECT_GT(std::filesystem::file_size(fst), 1000u);
}

TEST(RtlEngine, RejectsInvalidRuntime) {
  csgm::register_rtl_engine();
  auto e = csgm::make_engine("rtl", "small");
  const auto p = random_pair(17, 9, Cfg::MaxDisp, 1);
  csgm::Runtime rt = default_runtime<Cfg>(p.width, p.height);
  rt.num_disp = 3;
  EXPECT_THROW(e->run(p, rt), std::invalid_argument);
}

}  // namespace
