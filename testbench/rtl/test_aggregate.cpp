// AggregateRtl: csgm_aggregate (forward paths, stripe buffer, backward paths, sum) against
// csgm::aggregate (small configuration: 8-row stripes), fed with the model's costs of random pairs.
#include <gtest/gtest.h>

// CSGM_TEST_TOP / CSGM_TEST_TOP_HEADER / CSGM_TEST_CFG: the same suites on another configuration
// (testbench/rtl/CMakeLists.txt: t_k2, t_k4, the K-row wavefront)
#ifdef CSGM_TEST_TOP
#include CSGM_TEST_TOP_HEADER
#else
#include "Vcsgm_aggregate_small.h"
#endif
#include "bits.hpp"
#include "csgm_test_env.hpp"
#include "model_frames.hpp"
#include "scoreboard.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"
#include "test_images.hpp"

namespace {

#ifdef CSGM_TEST_TOP
using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
#else
using Cfg = csgm::params::Small;
using Top = Vcsgm_aggregate_small;
#endif
using namespace csgm::rtl;
// lane folding (t_l4, t_l8q): each pixel is LG beats of NL lanes in and out (docs/rtl.md)
constexpr int NL = Cfg::Lanes, LG = Cfg::LaneGroups;

struct InBeat {
  int c[NL] = {};  // the beat's lanes of C
  uint64_t cl = 0, cr = 0;  // the census words (the stripe buffer keeps them instead of C)
  int grey = 0, flags = 0;
};
struct OutBeat {
  int s[NL] = {};
  int x = 0, y = 0, flags = 0;
};

// OddWidth: 19 rows = two full 8-row stripes and a short one of 3
const auto kSizes = stage_sizes<Cfg>();

using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        for (int d = 0; d < NL; ++d) set_bits(t.in_cost_i, d * Cfg::CostW, Cfg::CostW, b.c[d]);
        t.in_cl_i = b.cl;
        t.in_cr_i = b.cr;
        t.in_grey_i = b.grey;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        for (int d = 0; d < NL; ++d)
          b.s[d] = static_cast<int>(get_bits(t.out_s_o, d * Cfg::AggCostW, Cfg::AggCostW));
        b.x = t.out_x_o;
        b.y = t.out_y_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);
}

void load_cfg(Bench& tb, const csgm::Runtime& rt) {
  tb.drv->width_i = rt.width;
  tb.drv->height_i = rt.height;
  tb.drv->num_disp_i = rt.num_disp;
  tb.drv->p1_i = rt.p1;
  tb.drv->p2_i = rt.p2;
  tb.drv->p2_adaptive_i = rt.p2_adaptive;
  tb.drv->p2_build_i = 1;
  tb.drv.tick();
  tb.drv->p2_build_i = 0;
  tb.drv.run_until([&] { return tb.drv->busy_o == 0; }, 1000);
}

void push_frame(Bench& tb, const ModelFrame<Cfg>& m) {
  const int w = m.rt.width, h = m.rt.height;
  for (int i = 0; i < w * h; ++i) {
    for (int g = 0; g < LG; ++g) {
      InBeat b;
      for (int d = 0; d < NL; ++d) b.c[d] = m.cost[i].c[g * NL + d];
      b.cl = m.cost[i].cl;
      b.cr = m.cost[i].cr;
      b.grey = m.cost[i].grey;
      b.flags = raster_flags(i, w, h);
      tb.src.push(b);
    }
  }
}

void compare(Scoreboard& sb, const ModelFrame<Cfg>& m, const std::vector<OutBeat>& got, size_t& k) {
  const int w = m.rt.width, h = m.rt.height;
  // k counts pixels; pixel k is beats k LG .. k LG + LG - 1
  for (size_t i = 0; i < m.agg.size() && (k + 1) * LG <= got.size(); ++i, ++k) {
    const auto& e = m.agg[i];
    for (int gi = 0; gi < LG; ++gi) {
      const OutBeat& g = got[k * LG + gi];
      sb.check("x", e.x, g.x, e.x, e.y);
      sb.check("y", e.y, g.y, e.x, e.y);
      for (int l = 0; l < NL; ++l) {
        const int d = gi * NL + l;
        if (d < m.rt.num_disp) sb.check("S", e.s[d], g.s[l], e.x, e.y, d);
      }
      sb.check("flags", backward_flags(e.x, e.y, w, h, Cfg::StripeRows), g.flags, e.x, e.y);
    }
  }
}

class AggregateRtl : public StageTest {};

TEST_P(AggregateRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  tb.drv.reset();
  // frames 0, 1 back to back with the defaults; frame 2 after a reconfiguration (other size,
  // fewer disparities, fixed P2)
  csgm::Runtime rt = default_runtime<Cfg>(sz.w, sz.h);
  std::vector<ModelFrame<Cfg>> frames;
  frames.push_back(run_model<Cfg>(random_pair(sz.w, sz.h, Cfg::MaxDisp, seed + 1), rt));
  frames.push_back(run_model<Cfg>(random_pair(sz.w, sz.h, Cfg::MaxDisp, seed + 2), rt));
  csgm::Runtime rt2 = rt;
  rt2.width = sz.w == 37 ? 23 : 37;
  rt2.height = sz.h == 19 ? 8 : 17;
  rt2.num_disp = 12;
  rt2.p1 = 7;
  rt2.p2 = 100;
  rt2.p2_adaptive = false;
  frames.push_back(run_model<Cfg>(random_pair(rt2.width, rt2.height, Cfg::MaxDisp, seed + 3), rt2));

  load_cfg(tb, rt);
  push_frame(tb, frames[0]);
  push_frame(tb, frames[1]);
  const size_t n01 = (frames[0].agg.size() + frames[1].agg.size()) * LG;
  ASSERT_TRUE(tb.run_to(n01)) << "timeout: " << tb.sink.received.size() << " of " << n01;
  for (int i = 0; i < 20; ++i) tb.drv.tick();
  load_cfg(tb, rt2);
  push_frame(tb, frames[2]);
  const size_t n = n01 + frames[2].agg.size() * LG;
  ASSERT_TRUE(tb.run_to(n)) << "timeout: " << tb.sink.received.size() << " of " << n;
  for (int i = 0; i < 50; ++i) tb.drv.tick();

  Scoreboard sb("aggregate", seed);
  sb.check_count("output beats", static_cast<long long>(n), static_cast<long long>(tb.sink.received.size()));
  size_t k = 0;
  for (const auto& f : frames) compare(sb, f, tb.sink.received, k);
  EXPECT_EQ(tb.drv.error_count(), 0u) << "RTL assertion failed";
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(AggregateRtl, kSizes);

/// The backward pass runs while the next stripe streams in: without stalls the input is never held
/// (one pixel per clock), also from one frame to the next, and the drain after the last frame is
/// one stripe.
TEST(AggregateRtlTiming, OnePixelPerClock) {
  const uint64_t seed = csgm::test::seed();
  Bench tb = make_bench(seed, kNoStalls);
  tb.drv.reset();
  const csgm::Runtime rt = default_runtime<Cfg>(Cfg::MaxWidth, Cfg::MaxHeight);
  const auto m = run_model<Cfg>(random_pair(rt.width, rt.height, Cfg::MaxDisp, seed), rt);
  load_cfg(tb, rt);
  push_frame(tb, m);
  push_frame(tb, m);
  const uint64_t c0 = tb.drv.cycles();
  ASSERT_TRUE(tb.run_to(2 * m.agg.size() * LG));
  const uint64_t cycles = tb.drv.cycles() - c0;
  // the K-row wavefront (RowsInterleave = K > 1) adds the latency of its four buffers (each of 2K
  // rows, both sections), below K rows each, and every pass its ragged end: RowsSkew (K - 1) K
  // steps (docs/rtl.md, "The K-row wavefront schedule"), which the input waits for where the
  // buffers do not absorb them (K = StripeRows)
  const int K = Cfg::RowsInterleave;
  const int wave_rows = K > 1 ? 4 * K : 0;
  const uint64_t passes = 2 * static_cast<uint64_t>((rt.height + Cfg::StripeRows - 1) / Cfg::StripeRows);
  const uint64_t tails = K > 1 ? (passes + 2) * Cfg::RowsSkew * (K - 1) * K : 0;
  std::cout << "[ timing   ] two frames " << cycles << " cycles, input held " << tb.src.stall_cycles()
            << " cycles (K = " << K << ")" << std::endl;
  EXPECT_LE(tb.src.stall_cycles(), tails) << "input held";
  // lane folding: LG cycles per pixel, in and out
  EXPECT_LE(cycles, static_cast<uint64_t>(LG) * rt.width * (2 * rt.height + Cfg::StripeRows + wave_rows) + 10 + tails);
  Scoreboard sb("aggregate", seed);
  size_t k = 0;
  compare(sb, m, tb.sink.received, k);
  compare(sb, m, tb.sink.received, k);
  EXPECT_TRUE(sb.ok()) << sb.first();
}

}  // namespace
