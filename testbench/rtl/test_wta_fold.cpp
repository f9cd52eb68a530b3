// WtaFoldRtl: csgm_wta_fold (the winner-takes-all stage over a lane-folded beat stream, F =
// MaxDisp / Lanes beats per pixel) against the model's csgm::wta / csgm::wta_pixel, on the
// configurations of testbench/rtl/CMakeLists.txt (t_l4: F = 4, t_l8q: F = 2, small: F = 1, where
// the folded module must give csgm_wta's words).  Every output beat is checked: the pixel's word,
// d*, confidence, x and flags on each of its F beats, and the beat's S lanes in order.
//   MatchesModel: the model's aggregated costs of three random frames (the stage suite: stalls x
//     sizes), against the model's wta stream.
//   Vectors: random S (full range, small ranges with many ties, many equal lanes), d* planted at
//     0, 1, D-2, D-1 and on both sides of every beat edge, second bests at |d - d*| = 2 and
//     uniqueness borderlines, for every num_disp (multiples of disp_step), uniqueness on/off,
//     subpixel on/off, under every stall pattern, against csgm::wta_pixel.
//   OneBeatPerCycle: without stalls the input is never held and the output beats come on
//     consecutive cycles (a pixel every F cycles), at the documented latency.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#ifndef CSGM_TEST_TOP
#error "test_wta_fold.cpp is built per configuration (csgm_rtl_test_cfg in testbench/rtl/CMakeLists.txt)"
#endif
#include CSGM_TEST_TOP_HEADER
#include "bits.hpp"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
using namespace csgm::rtl;
constexpr int D = Cfg::MaxDisp, L = Cfg::Lanes, F = D / L, A = Cfg::AggCostW;
static_assert(F * L == D, "Lanes divides MaxDisp");
constexpr int kSMax = (1 << A) - 1;

struct InBeat {
  int s[L] = {};
  int x = 0, flags = 0;
};
struct OutBeat {
  int word = 0, dint = 0, conf = 0, x = 0, flags = 0;
  int s[L] = {};
};
using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        for (int i = 0; i < L; ++i) set_bits(t.in_s_i, i * A, A, b.s[i]);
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
        for (int i = 0; i < L; ++i) b.s[i] = static_cast<int>(get_bits(t.out_s_o, i * A, A));
        return t.out_valid_o != 0;
      },
      seed, st);
}

void set_cfg(Bench& tb, const csgm::Runtime& rt) {
  tb.drv->num_disp_i = rt.num_disp;
  tb.drv->uniqueness_i = rt.uniqueness;
  tb.drv->subpixel_i = rt.subpixel;
}

/// One pixel: its D costs and position; expected word, d*, confidence.
struct Pixel {
  std::vector<int> s = std::vector<int>(D, 0);
  int x = 0, y = 0, flags = 0;
  int word = 0, dint = 0, conf = 0;
};

/// Queues the pixel's F beats.
void push_pixel(Bench& tb, const Pixel& p) {
  for (int g = 0; g < F; ++g) {
    InBeat b;
    for (int i = 0; i < L; ++i) b.s[i] = p.s[g * L + i];
    b.x = p.x;
    b.flags = p.flags;
    tb.src.push(b);
  }
}

/// Checks the F output beats of every pixel, starting at received beat `first`.
void check_beats(Scoreboard& sb, const Bench& tb, size_t first, const std::vector<Pixel>& px) {
  if (!sb.check_count("output beats", static_cast<long long>(first + F * px.size()),
                      static_cast<long long>(tb.sink.received.size())))
    return;
  size_t k = first;
  for (const Pixel& p : px)
    for (int g = 0; g < F; ++g, ++k) {
      const OutBeat& o = tb.sink.received[k];
      sb.check("word", p.word, o.word, p.x, p.y, g);
      sb.check("dint", p.dint, o.dint, p.x, p.y, g);
      sb.check("conf", p.conf, o.conf, p.x, p.y, g);
      sb.check("x", p.x, o.x, p.x, p.y, g);
      sb.check("flags", p.flags, o.flags, p.x, p.y, g);
      for (int i = 0; i < L; ++i) sb.check("S", p.s[g * L + i], o.s[i], p.x, p.y, g * L + i);
    }
}

void expect_model(Pixel& p, const csgm::Runtime& rt) {
  uint16_t ms[D];
  for (int d = 0; d < D; ++d) ms[d] = static_cast<uint16_t>(p.s[d]);
  const auto e = csgm::wta_pixel<Cfg>(ms, rt);
  p.word = e.word;
  p.dint = e.dint;
  p.conf = e.conf;
}

// ---- the model's frames --------------------------------------------------------------------------
const auto kSizes = stage_sizes<Cfg>();
class WtaFoldRtl : public StageTest {};

TEST_P(WtaFoldRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  const auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using Fr = ModelFrame<Cfg>;
  std::vector<Pixel> px;
  for (const auto& f : frames) {
    ASSERT_EQ(f.agg.size(), f.wta.size());
    for (size_t i = 0; i < f.agg.size(); ++i) {
      const auto& a = f.agg[i];
      const auto& e = f.wta[i];
      Pixel p;
      for (int d = 0; d < D; ++d) p.s[d] = a.s[d];
      p.x = a.x;
      p.y = a.y;
      p.flags = backward_flags(a.x, a.y, f.rt.width, f.rt.height, Cfg::StripeRows);
      p.word = e.word;
      p.dint = e.dint;
      p.conf = e.conf;
      px.push_back(p);
    }
  }
  size_t next = 0;
  ASSERT_TRUE((run_frames<Bench, Fr>(
      tb, frames, [&](const csgm::Runtime& rt) { set_cfg(tb, rt); },
      [&](const Fr& f) {
        for (size_t i = 0; i < f.agg.size(); ++i) push_pixel(tb, px[next++]);
      },
      [](const Fr& f) { return F * f.wta.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("wta_fold", seed);
  check_beats(sb, tb, 0, px);
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(WtaFoldRtl, kSizes);

// ---- directed and random vectors ----------------------------------------------------------------
/// Disparities worth a planted winner: the ends, their neighbours, both sides of every beat edge.
std::vector<int> special_disparities(int nd) {
  std::vector<int> v = {0, 1, nd - 2, nd - 1};
  for (int g = 1; g < F; ++g)
    for (int d : {g * L - 2, g * L - 1, g * L, g * L + 1}) v.push_back(d);
  std::vector<int> r;
  for (int d : v)
    if (d >= 0 && d < nd) r.push_back(d);
  return r;
}

/// A batch of pixels of every kind for one runtime setting.
std::vector<Pixel> make_vectors(std::mt19937_64& rng, const csgm::Runtime& rt, int n_random) {
  const int nd = rt.num_disp;
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::vector<Pixel> px;
  auto add = [&](Pixel p) {
    for (int& v : p.s) v = std::clamp(v, 0, kSMax);  // a planted value may leave the S range
    p.x = static_cast<int>(px.size()) % Cfg::MaxWidth;
    p.y = static_cast<int>(px.size()) / Cfg::MaxWidth;
    p.flags = uni(0, 15);
    expect_model(p, rt);
    px.push_back(p);
  };
  // random: full range, narrow ranges (ties everywhere), one value on many lanes
  for (int k = 0; k < n_random; ++k) {
    Pixel p;
    const int kind = k % 4;
    const int hi = kind == 0 ? kSMax : kind == 1 ? 3 : kind == 2 ? 40 : kSMax;
    const int common = uni(0, kSMax);
    for (int d = 0; d < D; ++d) p.s[d] = kind == 3 && uni(0, 3) != 0 ? common : uni(0, hi);
    add(p);
  }
  // planted winners
  for (int ds : special_disparities(nd))
    for (int variant = 0; variant < 8; ++variant) {
      Pixel p;
      const int c = uni(0, 600);
      for (int d = 0; d < D; ++d) p.s[d] = uni(c + 1, c + 900);
      p.s[ds] = c;
      switch (variant) {
        case 0:  // ties at every higher disparity that is not a neighbour: the winner stays
          for (int d = ds + 2; d < D; d += 3) p.s[d] = c;
          break;
        case 1:  // equal neighbours (den = 2 (a - c), q = 0 or the halves)
          if (ds >= 1) p.s[ds - 1] = c + 7;
          if (ds + 1 < D) p.s[ds + 1] = c + 7;
          break;
        case 2:  // a neighbour as good as the winner: lowest disparity wins
          if (ds + 1 < D) p.s[ds + 1] = c;
          break;
        case 3:  // the second best at distance 2, close to the uniqueness borderline
          if (ds + 2 < D) p.s[ds + 2] = c + c * rt.uniqueness / 100 + uni(-1, 1);
          if (ds - 2 >= 0) p.s[ds - 2] = c + c * rt.uniqueness / 100 + uni(0, 2);
          break;
        case 4:  // inactive lanes lower than everything
          for (int d = nd; d < D; ++d) p.s[d] = uni(0, c);
          break;
        case 5:  // the largest costs
          for (int d = 0; d < D; ++d) p.s[d] = uni(kSMax - 50, kSMax);
          p.s[ds] = kSMax - 60;
          break;
        case 6:  // all equal: d* = 0, S2 = S*
          for (int d = 0; d < D; ++d) p.s[d] = c;
          break;
        default:  // steep and shallow parabolas
          if (ds >= 1) p.s[ds - 1] = c + uni(1, 3);
          if (ds + 1 < D) p.s[ds + 1] = c + uni(1, 400);
          break;
      }
      add(p);
    }
  return px;
}

class WtaFoldRtlVectors : public ::testing::TestWithParam<Stalls> {};

TEST_P(WtaFoldRtlVectors, EveryRuntimeSetting) {
  const uint64_t seed = csgm::test::seed();
  std::mt19937_64 rng(seed);
  Bench tb = make_bench(seed, GetParam());
  Scoreboard sb("wta_fold", seed);
  csgm::Runtime rt = default_runtime<Cfg>(Cfg::MaxWidth, Cfg::MaxHeight);
  int settings = 0;
  for (int nd = D; nd >= Cfg::DispStep; nd -= Cfg::DispStep)
    for (int u : {0, 12, 45})
      for (bool sub : {false, true}) {
        rt.num_disp = nd;
        rt.uniqueness = u;
        rt.subpixel = sub;
        const auto px = make_vectors(rng, rt, 120);
        set_cfg(tb, rt);
        tb.drv.reset();  // the runtime values change between frames only
        const size_t first = tb.sink.received.size();
        for (const Pixel& p : px) push_pixel(tb, p);
        ASSERT_TRUE(tb.run_to(first + F * px.size())) << "timeout, num_disp " << nd;
        for (int k = 0; k < 30; ++k) tb.drv.tick();  // nothing more may come
        check_beats(sb, tb, first, px);
        ++settings;
      }
  EXPECT_GT(settings, 0);
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

INSTANTIATE_TEST_SUITE_P(Stalls, WtaFoldRtlVectors, ::testing::ValuesIn(kAllStalls),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- throughput and latency ----------------------------------------------------------------------
TEST(WtaFoldRtlTiming, OneBeatPerCycle) {
  const uint64_t seed = csgm::test::seed();
  std::mt19937_64 rng(seed);
  Bench tb = make_bench(seed, kNoStalls);
  csgm::Runtime rt = default_runtime<Cfg>(Cfg::MaxWidth, Cfg::MaxHeight);
  const auto px = make_vectors(rng, rt, 300);
  set_cfg(tb, rt);
  tb.drv.reset();
  std::vector<uint64_t> at;
  tb.sink.on_beat = [&](const OutBeat&) { at.push_back(tb.drv.cycles()); };
  const uint64_t start = tb.drv.cycles();  // the first input beat is accepted in this cycle
  for (const Pixel& p : px) push_pixel(tb, p);
  ASSERT_TRUE(tb.run_to(F * px.size()));
  EXPECT_EQ(tb.src.stall_cycles(), 0u) << "the input was held";
  size_t gaps = 0;
  for (size_t k = 1; k < at.size(); ++k) gaps += at[k] != at[k - 1] + 1;
  EXPECT_EQ(gaps, 0u) << "output bubbles";
  EXPECT_EQ(at.back() - at.front() + 1, F * px.size());
  // documented latency (rtl/csgm_wta_fold.sv): 2F + 2 TSL + DivStages + 6, TreeLevels 1, DivStages 8
  int tsl = 0;
  while ((1 << tsl) < L) ++tsl;
  EXPECT_EQ(at.front() - start, static_cast<uint64_t>(2 * F + 2 * tsl + 8 + 6));
  Scoreboard sb("wta_fold", seed);
  check_beats(sb, tb, 0, px);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

}  // namespace
