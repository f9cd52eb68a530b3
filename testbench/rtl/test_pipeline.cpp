// PipelineRtl: csgm_top (small configuration) against the whole model pipeline on every pixel:
// random pairs under stalls, frames back to back with different runtime values, real pairs cropped
// to the configuration, one pixel per clock, and the bad-stream rules of docs/rtl.md.
#include <gtest/gtest.h>

#include <algorithm>

// CSGM_TEST_TOP / CSGM_TEST_TOP_HEADER / CSGM_TEST_CFG: the same suites on another configuration
// (testbench/rtl/CMakeLists.txt: t_k2, t_k4, the K-row wavefront)
#ifdef CSGM_TEST_TOP
#include CSGM_TEST_TOP_HEADER
#else
#include "Vcsgm_top_small.h"
#endif
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "pipeline_check.hpp"
#include "stage_test.hpp"

namespace {

#ifdef CSGM_TEST_TOP
using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
#else
using Cfg = csgm::params::Small;
using Top = Vcsgm_top_small;
#endif
using namespace csgm::rtl;
using Runner = TestTopRunner<Cfg, Top>;

const auto kSizes = stage_sizes<Cfg>();

class PipelineRtl : public StageTest {};

TEST_P(PipelineRtl, RandomFramesMatchModel) {
  Runner r(seed, st);
  r.reset();
  // frames 0, 1 back to back with the defaults, frame 2 with other values (and size)
  const auto rts = three_frame_runtimes<Cfg>(sz.w, sz.h);
  std::vector<ModelFrame<Cfg>> frames;
  std::vector<csgm::GreyPair> pairs;
  for (size_t i = 0; i < rts.size(); ++i) {
    pairs.push_back(random_pair(rts[i].width, rts[i].height, Cfg::MaxDisp, seed + 1 + i));
    frames.push_back(run_model<Cfg>(pairs.back(), rts[i]));
  }
  ASSERT_TRUE(r.configure(rts[0]));
  r.push(frame_beats(pairs[0]));
  r.push(frame_beats(pairs[1]));
  const size_t n01 = pairs[0].left.size() + pairs[1].left.size();
  ASSERT_TRUE(r.run_to(n01)) << "timeout: " << r.out().size() << " of " << n01;
  ASSERT_TRUE(r.configure(rts[2]));
  r.push(frame_beats(pairs[2]));
  ASSERT_TRUE(r.run_to(n01 + pairs[2].left.size()));
  ASSERT_TRUE(r.run_idle());
  Scoreboard sb("pipeline", seed);
  sb.check_count("output beats", static_cast<long long>(n01 + pairs[2].left.size()), static_cast<long long>(r.out().size()));
  size_t k = 0;
  for (const auto& f : frames) check_frame(sb, f, r.out(), k);
  EXPECT_EQ(r.errors(), 0);
  EXPECT_EQ(r.stats().frames_done, 3u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(PipelineRtl, kSizes);

/// Runtime values swept frame after frame: every switch on and off, several disparity counts.
TEST(PipelineRtlParams, BackToBackWithDifferentValues) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kBothStalls);
  r.reset();
  Scoreboard sb("pipeline", seed);
  std::mt19937_64 rng(seed);
  size_t k = 0;
  for (int f = 0; f < 8; ++f) {
    csgm::Runtime rt = default_runtime<Cfg>(24 + static_cast<int>(rng() % 50), 9 + static_cast<int>(rng() % 30));
    rt.num_disp = Cfg::DispStep * (1 + static_cast<int>(rng() % (Cfg::MaxDisp / Cfg::DispStep)));
    rt.p1 = static_cast<int>(rng() % 40);
    rt.p2 = rt.p1 + static_cast<int>(rng() % (Cfg::P2Max - rt.p1 + 1));
    rt.p2_adaptive = rng() % 2;
    rt.uniqueness = (rng() % 3 == 0) ? 0 : static_cast<int>(rng() % 60);
    rt.lr_check = rng() % 2;
    rt.lr_tol = static_cast<int>(rng() % 3);
    rt.subpixel = rng() % 2;
    rt.median = rng() % 2;
    rt.fill = rng() % 2;
    const auto p = random_pair(rt.width, rt.height, Cfg::MaxDisp, seed + 100 + f);
    const auto m = run_model<Cfg>(p, rt);
    ASSERT_TRUE(r.configure(rt)) << "frame " << f;
    // two frames per configuration, back to back
    r.push(frame_beats(p));
    r.push(frame_beats(p));
    ASSERT_TRUE(r.run_to(k + 2 * p.left.size())) << "frame " << f;
    check_frame(sb, m, r.out(), k);
    check_frame(sb, m, r.out(), k);
    if (!sb.ok()) break;
  }
  EXPECT_EQ(r.errors(), 0);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

/// The largest penalties on uncorrelated noise (left and right independent, so every cost is high):
/// P1 from 64 up to P2 = P2Max, with and without the adaptive P2.  The penalty inputs' top bits and
/// the high ranges of the path costs, their sums and the WTA's costs are reached here and nowhere
/// else (the Verilator coverage of docs/reliability.md#coverage found them untoggled).
TEST(PipelineRtlParams, LargestPenaltiesOnNoise) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kNoStalls);
  r.reset();
  Scoreboard sb("pipeline", seed);
  std::mt19937_64 rng(seed);
  size_t k = 0;
  const int p1s[] = {Cfg::P2Max, 64, 64 + static_cast<int>(rng() % (Cfg::P2Max - 63)), 255};
  for (int f = 0; f < 4; ++f) {
    csgm::Runtime rt = default_runtime<Cfg>(Cfg::MaxWidth, Cfg::MaxHeight);
    rt.p2 = Cfg::P2Max;
    rt.p1 = p1s[f];
    rt.p2_adaptive = f == 3;
    rt.uniqueness = f == 2 ? 99 : 0;
    csgm::GreyPair p;
    p.width = rt.width;
    p.height = rt.height;
    for (int i = 0; i < rt.width * rt.height; ++i) {
      p.left.push_back(static_cast<uint8_t>(rng()));
      p.right.push_back(static_cast<uint8_t>(rng()));
    }
    const auto m = run_model<Cfg>(p, rt);
    ASSERT_TRUE(r.configure(rt)) << "frame " << f << ": p1 " << rt.p1 << ", p2 " << rt.p2;
    r.push(frame_beats(p));
    ASSERT_TRUE(r.run_to(k + p.left.size())) << "frame " << f;
    check_frame(sb, m, r.out(), k);
    if (!sb.ok()) break;
  }
  EXPECT_EQ(r.errors(), 0);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

/// Edge geometries back to back under stalls: the narrowest frames, heights that are a multiple of
/// the stripe height (the next frame's first stripe is written over the drain of the last one),
/// one row more or less than a stripe, a single short stripe.
TEST(PipelineRtlParams, EdgeGeometriesBackToBack) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kBothStalls);
  r.reset();
  Scoreboard sb("pipeline", seed);
  const int S = Cfg::StripeRows;
  const int sizes[][2] = {{5, 5}, {5, S}, {5, 2 * S}, {6, 3 * S}, {7, S + 1}, {Cfg::MaxWidth, S - 1},
                          {9, 2 * S - 1}, {Cfg::MaxWidth, Cfg::MaxHeight}};
  size_t k = 0;
  int f = 0;
  for (const auto& sz : sizes) {
    csgm::Runtime rt = default_runtime<Cfg>(sz[0], sz[1]);
    rt.num_disp = (f % 2) ? Cfg::MaxDisp : Cfg::DispStep;  // also more disparities than columns
    const auto p = random_pair(sz[0], sz[1], Cfg::MaxDisp, seed + 200 + f);
    const auto p2 = random_pair(sz[0], sz[1], Cfg::MaxDisp, seed + 300 + f);
    const auto m = run_model<Cfg>(p, rt), m2 = run_model<Cfg>(p2, rt);
    ASSERT_TRUE(r.configure(rt)) << sz[0] << "x" << sz[1];
    for (int rep = 0; rep < 2; ++rep) {
      r.push(frame_beats(p));
      r.push(frame_beats(p2));
    }
    ASSERT_TRUE(r.run_to(k + 4 * p.left.size())) << sz[0] << "x" << sz[1];
    for (int rep = 0; rep < 2; ++rep) {
      check_frame(sb, m, r.out(), k);
      check_frame(sb, m2, r.out(), k);
    }
    ++f;
    if (!sb.ok()) break;
  }
  EXPECT_EQ(r.errors(), 0);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

/// The K-row wavefront's edges (rows_interleave = K, skew s = RowsSkew; on K = 1 more edge
/// geometries): widths around the shortest row period s (K - 1) + 3 (narrower frames get idle
/// columns), heights one row more and one less than a multiple of K and of the stripe height (a
/// last group with idle slots, a short last pass), back to back under stalls.
TEST(PipelineRtlParams, WavefrontEdgesBackToBack) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kBothStalls);
  r.reset();
  Scoreboard sb("pipeline", seed);
  const int K = Cfg::RowsInterleave, S = Cfg::StripeRows;
  const int pmin = Cfg::RowsSkew * (K - 1) + 3;
  const int minw = Cfg::CensusW, minh = Cfg::CensusH;
  const int ws[] = {std::max(minw, pmin - 2), std::max(minw, pmin - 1), std::max(minw, pmin), std::max(minw, pmin + 1),
                    std::max(minw, 2 * pmin + 1)};
  const int hs[] = {std::max(minh, K + 1), std::max(minh, 2 * K - 1), S + 1, 2 * S - 1};
  size_t k = 0;
  int f = 0;
  for (int w : ws) {
    for (int h : hs) {
      if (w > Cfg::MaxWidth || h > Cfg::MaxHeight) continue;
      csgm::Runtime rt = default_runtime<Cfg>(w, h);
      rt.num_disp = (f % 2) ? Cfg::MaxDisp : Cfg::DispStep * 2;
      const auto p = random_pair(w, h, Cfg::MaxDisp, seed + 400 + f);
      const auto p2 = random_pair(w, h, Cfg::MaxDisp, seed + 500 + f);
      const auto m = run_model<Cfg>(p, rt), m2 = run_model<Cfg>(p2, rt);
      ASSERT_TRUE(r.configure(rt)) << w << "x" << h;
      r.push(frame_beats(p));
      r.push(frame_beats(p2));
      ASSERT_TRUE(r.run_to(k + 2 * p.left.size())) << w << "x" << h;
      check_frame(sb, m, r.out(), k);
      check_frame(sb, m2, r.out(), k);
      ++f;
      if (!sb.ok()) break;
    }
    if (!sb.ok()) break;
  }
  EXPECT_GE(f, 12);
  EXPECT_EQ(r.errors(), 0);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

/// Real pairs (Middlebury 2003), cropped to 96 x 72 around the centre.
TEST(PipelineRtlReal, MiddleburyCropsMatchModel) {
  const uint64_t seed = csgm::test::seed();
  int done = 0;
  for (const char* scene : {"tsukuba", "venus", "teddy", "cones"}) {
    const auto p = load_pair(csgm::test::pair_dir("middlebury2003", scene), Cfg::MaxWidth, Cfg::MaxHeight);
    if (p.width == 0) continue;
    Runner r(seed, kBothStalls);
    r.reset();
    const csgm::Runtime rt = default_runtime<Cfg>(p.width, p.height);
    const auto m = run_model<Cfg>(p, rt);
    ASSERT_TRUE(r.configure(rt));
    r.push(frame_beats(p));
    ASSERT_TRUE(r.run_to(p.left.size())) << scene;
    Scoreboard sb(std::string("pipeline ") + scene, seed);
    size_t k = 0;
    check_frame(sb, m, r.out(), k);
    EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
    ++done;
  }
  if (done == 0) GTEST_SKIP() << "no Middlebury 2003 pairs under " << csgm::test::datasets_dir();
}

/// One pixel per clock inside a frame: no input stall between the first and last beat of a
/// frame; the gap between back-to-back frames and the latency are printed and bounded.
TEST(PipelineRtlTiming, OnePixelPerClock) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kNoStalls);
  r.reset();
  const int w = Cfg::MaxWidth, h = Cfg::MaxHeight;
  const auto p = random_pair(w, h, Cfg::MaxDisp, seed);
  ASSERT_TRUE(r.configure(default_runtime<Cfg>(w, h)));
  const int n = 3;
  for (int i = 0; i < n; ++i) r.push(frame_beats(p));
  ASSERT_TRUE(r.run_to(static_cast<size_t>(n) * w * h));
  const auto& sof = r.stats().sof_cycles;
  ASSERT_EQ(sof.size(), static_cast<size_t>(n));
  const double period = static_cast<double>(sof[n - 1] - sof[0]) / (n - 1);
  const uint64_t latency = r.out()[0].cycle - sof[0];
  std::cout << "[ timing   ] " << w << "x" << h << ": frame period " << period << " cycles = " << period / (w * h)
            << " cycles/pixel; latency first in -> first out " << latency << " cycles ("
            << static_cast<double>(latency) / w << " rows)" << std::endl;
  // the input is held only while the census flushes a frame (Ry rows + Rx beats): the stripe
  // buffer, the reorder buffer and the fill's row buffers take the next frame while they drain
  // (lane folding, LaneGroups = F > 1: one pixel every F cycles, the input held F - 1 of them)
  const int ry = (Cfg::CensusH - 1) / 2, rx = (Cfg::CensusW - 1) / 2;
  constexpr int F = Cfg::LaneGroups;
  EXPECT_LE(period, static_cast<double>(F) * (static_cast<double>(w) * (h + ry) + rx + 4));
  EXPECT_LE(r.src.stall_cycles(), static_cast<uint64_t>(F) * (n - 1) * (w * ry + rx + 4) +
                                      static_cast<uint64_t>(F - 1) * n * w * h);
}

/// min_disp (docs/fixed_point.md s3a): frames back to back at the limits, +-1, 0 and +-D, odd widths
/// (one narrower than the offset), under stalls; an offset beyond the limit is refused (ErrCfg).
TEST(PipelineRtlParams, MinDispOffsets) {
  const uint64_t seed = csgm::test::seed();
  Runner r(seed, kBothStalls);
  r.reset();
  Scoreboard sb("pipeline", seed);
  std::mt19937_64 rng(seed);
  size_t k = 0;
  const int lim = Cfg::MinDispLimit;
  const int offsets[] = {-lim, 0, lim, -1, 1, -Cfg::MaxDisp, Cfg::MaxDisp, -lim / 2 - 1, lim / 2 + 1};
  const int widths[] = {17, 33, Cfg::MaxWidth, Cfg::CensusW, 61, 95, 24, 9, 40};
  for (int f = 0; f < 9; ++f) {
    csgm::Runtime rt = default_runtime<Cfg>(widths[f], 9 + static_cast<int>(rng() % 20));
    rt.min_disp = offsets[f];
    rt.num_disp = Cfg::DispStep * (1 + static_cast<int>(rng() % (Cfg::MaxDisp / Cfg::DispStep)));
    rt.lr_check = f % 3 != 2;
    rt.subpixel = f % 2 == 0;
    rt.median = f % 4 != 3;
    rt.fill = f % 5 != 4;
    const auto p = random_pair(rt.width, rt.height, Cfg::MaxDisp, seed + 300 + f);
    const auto m = run_model<Cfg>(p, rt);
    ASSERT_TRUE(r.configure(rt)) << "frame " << f << " min_disp " << rt.min_disp;
    r.push(frame_beats(p));
    r.push(frame_beats(p));
    ASSERT_TRUE(r.run_to(k + 2 * p.left.size())) << "frame " << f << " min_disp " << rt.min_disp;
    check_frame(sb, m, r.out(), k);
    check_frame(sb, m, r.out(), k);
    if (!sb.ok()) break;
  }
  EXPECT_EQ(r.errors(), 0);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
  for (int bad : {lim + 1, -lim - 1}) {
    csgm::Runtime rt = default_runtime<Cfg>(32, 16);
    rt.min_disp = bad;
    EXPECT_FALSE(r.configure(rt)) << "min_disp " << bad << " taken";
  }
}

}  // namespace
