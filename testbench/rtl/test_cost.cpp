// CostRtl: csgm_cost against csgm::cost (small configuration), random census words, under stalls.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "Vcsgm_cost_small.h"
#include "bits.hpp"
#include "csgm/cost.hpp"
#include "csgm_test_env.hpp"
#include "scoreboard.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"
#include "test_images.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_cost_small;
using namespace csgm::rtl;

struct InBeat {
  uint64_t cl = 0, cr = 0;
  int grey = 0, flags = 0;
};
struct OutBeat {
  int c[Cfg::MaxDisp] = {};
  int grey = 0, flags = 0;
};

const auto kSizes = stage_sizes<Cfg>(12);

class CostRtl : public StageTest {};

TEST_P(CostRtl, MatchesModel) {
  StageBench<Top, InBeat, OutBeat> tb(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_cl_i = static_cast<uint32_t>(b.cl);
        t.in_cr_i = static_cast<uint32_t>(b.cr);
        t.in_grey_i = b.grey;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        for (int d = 0; d < Cfg::MaxDisp; ++d)
          b.c[d] = static_cast<int>(get_bits(t.out_cost_o, d * Cfg::CostW, Cfg::CostW));
        b.grey = t.out_grey_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);

  struct Frame {
    int w, h, nd;
    std::vector<csgm::CensusTok> in;
  };
  std::mt19937_64 rng(seed);
  const uint64_t mask = (uint64_t{1} << Cfg::CensusBits) - 1;
  auto make = [&](int w, int h, int nd) {
    Frame f{w, h, nd, {}};
    for (int i = 0; i < w * h; ++i) {
      csgm::CensusTok t;
      t.cl = rng() & mask;
      // mostly similar words, so costs span the whole range
      t.cr = (rng() % 3 == 0) ? (rng() & mask) : (t.cl ^ (rng() & rng() & mask));
      t.grey = static_cast<uint8_t>(rng());
      f.in.push_back(t);
    }
    return f;
  };
  std::vector<Frame> frames = {make(sz.w, sz.h, Cfg::MaxDisp), make(sz.w, sz.h, Cfg::MaxDisp),
                               make(sz.w == 37 ? 11 : 37, 7, 8)};
  Scoreboard sb("cost", seed);
  tb.drv->num_disp_i = Cfg::MaxDisp;
  tb.drv.reset();
  size_t total = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (f == 2) {
      ASSERT_TRUE(tb.run_to(total)) << "timeout before frame 2";
      tb.drv->num_disp_i = frames[f].nd;
    }
    for (int i = 0; i < frames[f].w * frames[f].h; ++i) {
      const auto& t = frames[f].in[i];
      tb.src.push({t.cl, t.cr, t.grey, raster_flags(i, frames[f].w, frames[f].h)});
    }
    total += frames[f].in.size();
  }
  ASSERT_TRUE(tb.run_to(total)) << "timeout: " << tb.sink.received.size() << " of " << total;
  for (int i = 0; i < 20; ++i) tb.drv.tick();
  sb.check_count("output beats", static_cast<long long>(total), static_cast<long long>(tb.sink.received.size()));
  size_t k = 0;
  for (const Frame& fr : frames) {
    csgm::Runtime rt;
    rt.width = fr.w;
    rt.height = fr.h;
    rt.num_disp = fr.nd;
    csgm::stream<csgm::CensusTok> in;
    csgm::stream<csgm::CostTok<Cfg>> out;
    for (const auto& t : fr.in) in.write(t);
    csgm::CostState<Cfg> cs{};
    csgm::cost<Cfg>(in, out, rt, cs);
    for (int i = 0; i < fr.w * fr.h && k < tb.sink.received.size(); ++i, ++k) {
      const auto e = out.read();
      const OutBeat& g = tb.sink.received[k];
      const int x = i % fr.w, y = i / fr.w;
      for (int d = 0; d < Cfg::MaxDisp; ++d) sb.check("C", d < fr.nd ? e.c[d] : 0, g.c[d], x, y, d);
      sb.check("grey", e.grey, g.grey, x, y);
      sb.check("flags", raster_flags(i, fr.w, fr.h), g.flags, x, y);
    }
  }
  EXPECT_EQ(tb.drv.error_count(), 0u) << "RTL assertion failed";
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(CostRtl, kSizes);

/// docs/fixed_point.md s3: where x - d < 0 the right word of column 0 is used.
TEST(CostRtlRules, LeftBorderClampsRightColumn) {
  const uint64_t seed = csgm::test::seed();
  StageBench<Top, InBeat, OutBeat> tb(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_cl_i = static_cast<uint32_t>(b.cl);
        t.in_cr_i = static_cast<uint32_t>(b.cr);
        t.in_grey_i = b.grey;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        for (int d = 0; d < Cfg::MaxDisp; ++d)
          b.c[d] = static_cast<int>(get_bits(t.out_cost_o, d * Cfg::CostW, Cfg::CostW));
        return t.out_valid_o != 0;
      },
      seed, kNoStalls);
  tb.drv->num_disp_i = Cfg::MaxDisp;
  tb.drv.reset();
  // row of 8: cl = 0 everywhere, cr(0) = all ones, cr(x > 0) = 0  =>  C(x, d) = CensusBits iff x - d <= 0
  const int w = 8, h = 1;
  const uint64_t ones = (uint64_t{1} << Cfg::CensusBits) - 1;
  for (int x = 0; x < w; ++x) tb.src.push({0, x == 0 ? ones : 0, 0, raster_flags(x, w, h)});
  ASSERT_TRUE(tb.run_to(w));
  for (int x = 0; x < w; ++x)
    for (int d = 0; d < Cfg::MaxDisp; ++d)
      EXPECT_EQ(tb.sink.received[x].c[d], x - d <= 0 ? Cfg::CensusBits : 0) << "x=" << x << " d=" << d;
}

}  // namespace
