// WtaRtl: csgm_wta against csgm::wta (small configuration) on the model's aggregated costs, and
// the rules of docs/fixed_point.md s7 on directed vectors.
#include <gtest/gtest.h>

#include "Vcsgm_wta_small.h"
#include "bits.hpp"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_wta_small;
using namespace csgm::rtl;
constexpr int D = Cfg::MaxDisp, A = Cfg::AggCostW;

struct InBeat {
  int s[D] = {};
  int x = 0, flags = 0;
};
struct OutBeat {
  int word = 0, dint = 0, conf = 0, x = 0, flags = 0;
  int s[D] = {};
};
using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        for (int d = 0; d < D; ++d) set_bits(t.in_s_i, d * A, A, b.s[d]);
        t.in_x_i = b.x;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        b.word = t.out_word_o;
        b.dint = t.out_dint_o;
        b.conf = t.out_conf_o;
        b.x = t.out_x_o;
        b.flags = t.out_flags_o;
        for (int d = 0; d < D; ++d) b.s[d] = static_cast<int>(get_bits(t.out_s_o, d * A, A));
        return t.out_valid_o != 0;
      },
      seed, st);
}

void set_cfg(Bench& tb, const csgm::Runtime& rt) {
  tb.drv->num_disp_i = rt.num_disp;
  tb.drv->uniqueness_i = rt.uniqueness;
  tb.drv->subpixel_i = rt.subpixel;
}

const auto kSizes = stage_sizes<Cfg>();
class WtaRtl : public StageTest {};

TEST_P(WtaRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  const auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using F = ModelFrame<Cfg>;
  ASSERT_TRUE((run_frames<Bench, F>(
      tb, frames, [&](const csgm::Runtime& rt) { set_cfg(tb, rt); },
      [&](const F& f) {
        for (const auto& a : f.agg) {
          InBeat b;
          for (int d = 0; d < D; ++d) b.s[d] = a.s[d];
          b.x = a.x;
          b.flags = backward_flags(a.x, a.y, f.rt.width, f.rt.height, Cfg::StripeRows);
          tb.src.push(b);
        }
      },
      [](const F& f) { return f.wta.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("wta", seed);
  size_t k = 0;
  for (const auto& f : frames)
    for (size_t i = 0; i < f.wta.size(); ++i, ++k) {
      const auto& e = f.wta[i];
      const OutBeat& g = tb.sink.received[k];
      sb.check("word", e.word, g.word, e.x, e.y);
      sb.check("dint", e.dint, g.dint, e.x, e.y);
      sb.check("conf", e.conf, g.conf, e.x, e.y);
      sb.check("x", e.x, g.x, e.x, e.y);
      sb.check("flags", backward_flags(e.x, e.y, f.rt.width, f.rt.height, Cfg::StripeRows), g.flags, e.x, e.y);
      for (int d = 0; d < f.rt.num_disp; ++d) sb.check("S", e.s[d], g.s[d], e.x, e.y, d);
    }
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(WtaRtl, kSizes);

/// Directed vectors: one beat per vector, RTL against csgm::wta_pixel.
class WtaRtlRules : public ::testing::Test {
 protected:
  OutBeat run(const std::vector<int>& s, const csgm::Runtime& rt) {
    Bench tb = make_bench(1, kNoStalls);
    set_cfg(tb, rt);
    tb.drv.reset();
    InBeat b;
    for (int d = 0; d < D; ++d) b.s[d] = d < static_cast<int>(s.size()) ? s[d] : 0;
    b.flags = 15;
    tb.src.push(b);
    EXPECT_TRUE(tb.run_to(1));
    uint16_t ms[D] = {};
    for (int d = 0; d < D; ++d) ms[d] = static_cast<uint16_t>(b.s[d]);
    const auto e = csgm::wta_pixel<Cfg>(ms, rt);
    const OutBeat g = tb.sink.received.at(0);
    EXPECT_EQ(g.word, e.word);
    EXPECT_EQ(g.dint, e.dint);
    EXPECT_EQ(g.conf, e.conf);
    return g;
  }
  csgm::Runtime rt = default_runtime<Cfg>(16, 16);
};

TEST_F(WtaRtlRules, TieGoesToLowestDisparity) {
  rt.uniqueness = 0;
  rt.subpixel = false;
  std::vector<int> s(D, 900);
  s[9] = 100;
  s[4] = 100;
  s[12] = 100;
  EXPECT_EQ(run(s, rt).dint, 4);
}

TEST_F(WtaRtlRules, UniquenessRule) {
  rt.uniqueness = 30;
  std::vector<int> s(D, 900);
  s[5] = 100;
  s[11] = 142;  // 100*100 = 10000 <= 70*142 = 9940? no: invalid
  EXPECT_EQ(run(s, rt).word, 0xFFFF);
  s[11] = 143;  // 10000 <= 10010: valid
  EXPECT_NE(run(s, rt).word, 0xFFFF);
  s[6] = 100;  // a neighbour of the winner does not count
  s[11] = 900;
  EXPECT_NE(run(s, rt).word, 0xFFFF);
}

TEST_F(WtaRtlRules, SubpixelRounding) {
  rt.uniqueness = 0;
  rt.subpixel = true;
  for (int a = 100; a < 140; a += 3)
    for (int b = 100; b < 140; b += 5) {
      std::vector<int> s(D, 2000);
      s[6] = a;
      s[7] = 100;
      s[8] = b;
      run(s, rt);  // compared with the model inside
    }
}

TEST_F(WtaRtlRules, ConfidenceBounds) {
  rt.uniqueness = 0;
  std::vector<int> s(D, 0);
  EXPECT_EQ(run(s, rt).conf, 0);  // S2 = 0
  rt.num_disp = 4;
  std::vector<int> t = {10, 5, 10, 4000};
  run(t, rt);
}

}  // namespace
