// BadStreamRtl: csgm_top (small configuration) on malformed input (docs/rtl.md, "Bad streams"):
// every case sets its status bit, the frame it hits still comes out with exactly width x height
// words (padded or cut), nothing hangs, and the next well-formed frame is bit-exact.
#include <gtest/gtest.h>

#include "Vcsgm_top_small.h"
#include "csgm_test_env.hpp"
#include "pipeline_check.hpp"
#include "test_images.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_top_small;
using namespace csgm::rtl;
using Runner = TestTopRunner<Cfg, Top>;

constexpr int W = 37, H = 19;

class BadStreamRtl : public ::testing::Test {
 protected:
  void SetUp() override {
    seed = csgm::test::seed();
    rt = default_runtime<Cfg>(W, H);
    good = random_pair(W, H, Cfg::MaxDisp, seed + 7);
    model = run_model<Cfg>(good, rt);
    r.reset(new Runner(seed, kBothStalls));
    r->reset();
    ASSERT_TRUE(r->configure(rt));
  }
  /// After the bad input: a good frame; `bad_frames` frames of W*H words come first.
  void expect_recovery(int bad_frames, int err_bits) {
    r->push(frame_beats(good));
    const size_t n = static_cast<size_t>(bad_frames + 1) * W * H;
    ASSERT_TRUE(r->run_to(n, 20000000)) << "hang: " << r->out().size() << " of " << n << " words";
    ASSERT_TRUE(r->run_idle(2000000)) << "core not idle after the frames";
    EXPECT_EQ(r->out().size(), n) << "words per frame must stay width x height";
    EXPECT_EQ(r->errors() & err_bits, err_bits) << "status bits " << r->errors();
    Scoreboard sb("pipeline after a bad stream", seed);
    size_t k = static_cast<size_t>(bad_frames) * W * H;
    check_frame(sb, model, r->out(), k);
    EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
    // the status bits clear on request
    r->clear_status();
    r->drv.tick();
    r->drv.tick();
    EXPECT_EQ(r->errors(), 0);
  }
  std::vector<AxisIn> beats(uint64_t s) { return frame_beats(random_pair(W, H, Cfg::MaxDisp, s)); }

  uint64_t seed = 0;
  csgm::Runtime rt;
  csgm::GreyPair good;
  ModelFrame<Cfg> model;
  std::unique_ptr<Runner> r;
};

TEST_F(BadStreamRtl, ShortLineIsPadded) {
  auto b = beats(seed + 1);
  // row 3 ends 5 pixels early
  const int y = 3;
  b.erase(b.begin() + y * W + W - 5, b.begin() + (y + 1) * W);
  b[y * W + W - 6].eol = true;
  r->push(b);
  expect_recovery(1, kErrShortLine);
}

TEST_F(BadStreamRtl, LongLineIsCut) {
  auto b = beats(seed + 2);
  const int y = 5;
  b[y * W + W - 1].eol = false;
  std::vector<AxisIn> extra(6, AxisIn{1, 2, false, false});
  extra.back().eol = true;
  b.insert(b.begin() + (y + 1) * W, extra.begin(), extra.end());
  r->push(b);
  expect_recovery(1, kErrLongLine);
}

TEST_F(BadStreamRtl, LastLineWithoutTlast) {
  auto b = beats(seed + 3);
  b.back().eol = false;
  r->push(b);
  expect_recovery(1, kErrLongLine);
}

TEST_F(BadStreamRtl, BeatsWithoutStartOfFrameAreDropped) {
  std::vector<AxisIn> junk(23, AxisIn{9, 9, false, false});
  junk[10].eol = true;
  r->push(junk);
  expect_recovery(0, kErrMissingSof);
}

TEST_F(BadStreamRtl, WholeFrameWithoutTuserIsDropped) {
  auto b = beats(seed + 4);
  b[0].sof = false;
  r->push(b);
  expect_recovery(0, kErrMissingSof);
}

TEST_F(BadStreamRtl, EarlyStartOfFramePadsTheCutFrame) {
  auto b = beats(seed + 5);
  b.resize(static_cast<size_t>(W) * (H / 2) + 4);  // the frame stops in the middle of a line
  r->push(b);
  expect_recovery(1, kErrEarlySof);
}

TEST_F(BadStreamRtl, ResetInTheMiddleOfAFrame) {
  r->push(beats(seed + 6));
  r->drv.run_until([&] { return r->stats().in_beats > static_cast<uint64_t>(W * H * 2 / 3); }, 1000000);
  r->src.clear();
  r->reset();
  const size_t before = r->out().size();
  ASSERT_TRUE(r->configure(rt));
  r->push(frame_beats(good));
  ASSERT_TRUE(r->run_to(before + static_cast<size_t>(W) * H, 20000000)) << "hang after reset";
  ASSERT_TRUE(r->run_idle(2000000));
  EXPECT_EQ(r->out().size(), before + static_cast<size_t>(W) * H);
  Scoreboard sb("pipeline after reset", seed);
  size_t k = before;
  check_frame(sb, model, r->out(), k);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

TEST_F(BadStreamRtl, BadConfigurationIsRefused) {
  csgm::Runtime bad = rt;
  for (const int nd : {Cfg::DispStep + 1, Cfg::DispStep + 2, Cfg::DispStep + 3}) {  // not multiples of the step
    bad.num_disp = nd;
    EXPECT_FALSE(r->configure(bad)) << "num_disp " << nd;
    EXPECT_NE(r->errors() & kErrCfg, 0) << "num_disp " << nd;
  }
  bad = rt;
  bad.p1 = Cfg::P2Max;
  bad.p2 = Cfg::P2Max + 1;  // above the bound of the configuration
  EXPECT_FALSE(r->configure(bad));
  bad = rt;
  bad.p1 = 50;
  bad.p2 = 40;  // p1 > p2
  EXPECT_FALSE(r->configure(bad));
  // the previous values stay in force
  r->clear_status();
  r->drv.tick();
  r->drv.tick();
  expect_recovery(0, 0);
}

}  // namespace
