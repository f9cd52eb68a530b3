// CostFoldRtl: csgm_cost_fold (lane folding, issue 14) against csgm::cost, bit for bit on every beat:
// F = MaxDisp / Lanes beats per pixel, beat g the costs of d = g*Lanes .. g*Lanes + Lanes - 1 and
// cl, cr, grey, flags repeated; random census words (mostly similar, so costs span the range),
// num_disp below MaxDisp (also inside a lane group), frames back to back, under stalls, and one beat
// per cycle sustained without stalls.  Built per configuration by csgm_rtl_test_cfg
// (testbench/rtl/CMakeLists.txt: t_l4, t_l8q and, F = 1, small); test names prefixed with it.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include CSGM_TEST_TOP_HEADER
#include "bits.hpp"
#include "csgm/cost.hpp"
#include "csgm_test_env.hpp"
#include "scoreboard.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"
#include "test_images.hpp"

namespace {

using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
using namespace csgm::rtl;
constexpr int L = Cfg::Lanes, F = Cfg::MaxDisp / Cfg::Lanes;
static_assert(F == Cfg::LaneGroups, "LaneGroups = MaxDisp / Lanes");

struct InBeat {
  uint64_t cl = 0, cr = 0;
  int grey = 0, flags = 0;
};
struct OutBeat {
  int c[L] = {};
  uint64_t cl = 0, cr = 0;
  int grey = 0, flags = 0;
  uint64_t cycle = 0;
};
using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_cl_i = b.cl;
        t.in_cr_i = b.cr;
        t.in_grey_i = b.grey;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        for (int i = 0; i < L; ++i) b.c[i] = static_cast<int>(get_bits(t.out_cost_o, i * Cfg::CostW, Cfg::CostW));
        b.cl = t.out_cl_o;
        b.cr = t.out_cr_o;
        b.grey = t.out_grey_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);
}

struct Frame {
  int w, h, nd;
  std::vector<csgm::CensusTok> in;
};

Frame make_frame(std::mt19937_64& rng, int w, int h, int nd) {
  const uint64_t mask = Cfg::CensusBits >= 64 ? ~uint64_t{0} : (uint64_t{1} << Cfg::CensusBits) - 1;
  Frame f{w, h, nd, {}};
  for (int i = 0; i < w * h; ++i) {
    csgm::CensusTok t;
    t.cl = rng() & mask;
    t.cr = (rng() % 3 == 0) ? (rng() & mask) : (t.cl ^ (rng() & rng() & mask));
    t.grey = static_cast<uint8_t>(rng());
    f.in.push_back(t);
  }
  return f;
}

/// The model's costs of a frame (fresh state, as csgm_cost's window restarts at every row).
std::vector<csgm::CostTok<Cfg>> model_costs(const Frame& fr) {
  csgm::Runtime rt;
  rt.width = fr.w;
  rt.height = fr.h;
  rt.num_disp = fr.nd;
  csgm::stream<csgm::CensusTok> in;
  csgm::stream<csgm::CostTok<Cfg>> out;
  for (const auto& t : fr.in) in.write(t);
  csgm::CostState<Cfg> cs{};
  csgm::cost<Cfg>(in, out, rt, cs);
  std::vector<csgm::CostTok<Cfg>> v;
  while (!out.empty()) v.push_back(out.read());
  return v;
}

/// Runs the frames (0 and 1 back to back, later ones after a drain with their own num_disp) and
/// compares every beat with the model.  Returns the number of beats compared.
size_t run_and_check(Bench& tb, const std::vector<Frame>& frames, Scoreboard& sb) {
  tb.sink.on_beat = [&tb](const OutBeat&) { tb.sink.received.back().cycle = tb.drv.cycles(); };
  tb.drv->num_disp_i = frames[0].nd;
  tb.drv.reset();
  size_t total = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (f >= 2) {
      EXPECT_TRUE(tb.run_to(total)) << "timeout before frame " << f;
      for (int k = 0; k < 5; ++k) tb.drv.tick();
      tb.drv->num_disp_i = frames[f].nd;
    }
    for (int i = 0; i < frames[f].w * frames[f].h; ++i) {
      const auto& t = frames[f].in[i];
      tb.src.push({t.cl, t.cr, t.grey, raster_flags(i, frames[f].w, frames[f].h)});
    }
    total += frames[f].in.size() * F;
  }
  EXPECT_TRUE(tb.run_to(total)) << "timeout: " << tb.sink.received.size() << " of " << total;
  for (int i = 0; i < 30; ++i) tb.drv.tick();
  sb.check_count("output beats", static_cast<long long>(total), static_cast<long long>(tb.sink.received.size()));
  size_t k = 0;
  for (const Frame& fr : frames) {
    const auto exp = model_costs(fr);
    for (int p = 0; p < fr.w * fr.h; ++p) {
      const int x = p % fr.w, y = p / fr.w;
      for (int g = 0; g < F; ++g, ++k) {
        if (k >= tb.sink.received.size()) return k;
        const OutBeat& b = tb.sink.received[k];
        for (int i = 0; i < L; ++i) {
          const int d = g * L + i;
          sb.check("C", d < fr.nd ? static_cast<int>(exp[p].c[d]) : 0, b.c[i], x, y, d);
        }
        sb.check("cl", static_cast<long long>(fr.in[p].cl), static_cast<long long>(b.cl), x, y, g);
        sb.check("cr", static_cast<long long>(fr.in[p].cr), static_cast<long long>(b.cr), x, y, g);
        sb.check("grey", fr.in[p].grey, b.grey, x, y, g);
        sb.check("flags", raster_flags(p, fr.w, fr.h), b.flags, x, y, g);
      }
    }
  }
  return k;
}

const auto kSizes = stage_sizes<Cfg>(12);
class CostFoldRtl : public StageTest {};

TEST_P(CostFoldRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  std::mt19937_64 rng(seed);
  const int w2 = sz.w == 37 ? 11 : 37;
  // num_disp: MaxDisp, then MaxDisp - DispStep (a lane-group boundary or inside a group), then 7
  // (inside a group for every L > 1 that does not divide 7)
  std::vector<Frame> frames = {make_frame(rng, sz.w, sz.h, Cfg::MaxDisp), make_frame(rng, sz.w, sz.h, Cfg::MaxDisp),
                               make_frame(rng, w2, 7, Cfg::MaxDisp - Cfg::DispStep), make_frame(rng, 9, 3, 7)};
  Scoreboard sb("cost_fold", seed);
  run_and_check(tb, frames, sb);
  EXPECT_EQ(tb.drv.error_count(), 0u) << "RTL assertion failed";
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(CostFoldRtl, kSizes);

/// Without stalls the stage gives one beat per cycle, a pixel every F cycles, across rows and the
/// two back-to-back frames: no bubble at a pixel, row or frame boundary.
TEST(CostFoldRtlRate, OneBeatPerCycleSustained) {
  const uint64_t seed = csgm::test::seed();
  Bench tb = make_bench(seed, kNoStalls);
  std::mt19937_64 rng(seed);
  std::vector<Frame> frames = {make_frame(rng, 37, 5, Cfg::MaxDisp), make_frame(rng, 37, 5, Cfg::MaxDisp)};
  Scoreboard sb("cost_fold", seed);
  const size_t n = run_and_check(tb, frames, sb);
  ASSERT_EQ(n, static_cast<size_t>(2 * 37 * 5 * F));
  EXPECT_TRUE(sb.ok()) << sb.first();
  const auto& r = tb.sink.received;
  size_t gaps = 0;
  for (size_t k = 1; k < r.size(); ++k) gaps += r[k].cycle != r[k - 1].cycle + 1;
  EXPECT_EQ(gaps, 0u) << "beats: " << r.size() << ", first at cycle " << r.front().cycle << ", last at "
                      << r.back().cycle;
  EXPECT_EQ(r.back().cycle - r.front().cycle + 1, r.size());
}

/// docs/fixed_point.md s3 on every lane group: where x - d < 0 the right word of column 0 is used.
TEST(CostFoldRtlRules, LeftBorderClampsRightColumn) {
  const uint64_t seed = csgm::test::seed();
  Bench tb = make_bench(seed, kBothStalls);
  tb.drv->num_disp_i = Cfg::MaxDisp;
  tb.drv.reset();
  // two rows of MaxDisp + 3: cl = 0, cr(0) = all ones, cr(x > 0) = 0  =>  C(x, d) = CensusBits iff x - d <= 0
  const int w = Cfg::MaxDisp + 3, h = 2;
  const uint64_t ones = Cfg::CensusBits >= 64 ? ~uint64_t{0} : (uint64_t{1} << Cfg::CensusBits) - 1;
  for (int i = 0; i < w * h; ++i) tb.src.push({0, i % w == 0 ? ones : 0, 0, raster_flags(i, w, h)});
  ASSERT_TRUE(tb.run_to(static_cast<size_t>(w * h * F)));
  for (int i = 0; i < w * h; ++i)
    for (int g = 0; g < F; ++g)
      for (int l = 0; l < L; ++l) {
        const int x = i % w, d = g * L + l;
        EXPECT_EQ(tb.sink.received[static_cast<size_t>(i * F + g)].c[l], x - d <= 0 ? Cfg::CensusBits : 0)
            << "x=" << x << " d=" << d;
      }
}

}  // namespace
