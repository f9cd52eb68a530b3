// MedianRtl: csgm_median against csgm::median (small configuration) on the model's filled words;
// the payload (unfilled word, confidence) comes out with its own pixel.
#include <gtest/gtest.h>

#include "Vcsgm_median_small.h"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_median_small;
using namespace csgm::rtl;

struct InBeat {
  int word = 0, pay = 0;
  bool sof = false;
};
struct OutBeat {
  int word = 0, pay = 0, flags = 0;
};
using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_word_i = b.word;
        t.in_pay_i = b.pay;
        t.in_sof_i = b.sof;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        b.word = t.out_word_o;
        b.pay = t.out_pay_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);
}

const auto kSizes = stage_sizes<Cfg>();
class MedianRtl : public StageTest {};

TEST_P(MedianRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using F = ModelFrame<Cfg>;
  ASSERT_TRUE((run_frames<Bench, F>(
      tb, frames,
      [&](const csgm::Runtime& rt) {
        tb.drv->width_i = rt.width;
        tb.drv->height_i = rt.height;
        tb.drv->median_i = rt.median;
      },
      [&](const F& f) {
        for (size_t i = 0; i < f.filled.size(); ++i)
          tb.src.push({f.filled[i].word, (f.unfilled[i].conf << 16) | f.unfilled[i].word, i == 0});
      },
      [](const F& f) { return f.out.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("median", seed);
  size_t k = 0;
  for (const auto& f : frames)
    for (size_t i = 0; i < f.out.size(); ++i, ++k) {
      const int x = static_cast<int>(i) % f.rt.width, y = static_cast<int>(i) / f.rt.width;
      const OutBeat& g = tb.sink.received[k];
      sb.check("word", f.out[i].disp, g.word, x, y);
      sb.check("unfilled", f.unfilled[i].word, g.pay & 0xFFFF, x, y);
      sb.check("conf", f.unfilled[i].conf, g.pay >> 16, x, y);
      sb.check("flags", raster_flags(static_cast<int>(i), f.rt.width, f.rt.height), g.flags, x, y);
    }
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(MedianRtl, kSizes);

/// docs/fixed_point.md s10: the invalid marker sorts as the largest word; 5 of 9 invalid -> invalid.
TEST(MedianRtlRules, InvalidSortsLargest) {
  const int I = 0xFFFF;
  auto run = [](const int* img) {
    Bench tb = make_bench(1, kNoStalls);
    tb.drv->width_i = 5;
    tb.drv->height_i = 5;
    tb.drv->median_i = 1;
    tb.drv.reset();
    for (int i = 0; i < 25; ++i) tb.src.push({img[i], 0, i == 0});
    EXPECT_TRUE(tb.run_to(25));
    return tb.sink.received.at(12).word;
  };
  // centre 3x3 block (rows 1..3, cols 1..3) holds 4 invalid and 5 valid words
  int img[25];
  for (int i = 0; i < 25; ++i) img[i] = 100 + i;
  img[6] = img[8] = img[16] = img[18] = I;
  // around (2, 2): 107, 111, 112, 113, 117 valid -> the 5th smallest is 117
  EXPECT_EQ(run(img), 117);
  img[12] = I;  // now 5 of 9 invalid
  EXPECT_EQ(run(img), I);
}

}  // namespace
