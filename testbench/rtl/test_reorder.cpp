// ReorderRtl: csgm_reorder against csgm::reorder (small configuration): backward order in, raster out.
#include <gtest/gtest.h>

#include "Vcsgm_reorder_small.h"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_reorder_small;
using namespace csgm::rtl;

struct InBeat {
  int word = 0, conf = 0, flags = 0;
};
using OutBeat = InBeat;
using Bench = StageBench<Top, InBeat, OutBeat>;

const auto kSizes = stage_sizes<Cfg>();
class ReorderRtl : public StageTest {};

TEST_P(ReorderRtl, MatchesModel) {
  Bench tb(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_word_i = b.word;
        t.in_conf_i = b.conf;
        t.in_flags_i = b.flags;
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        b.word = t.out_word_o;
        b.conf = t.out_conf_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);
  auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using F = ModelFrame<Cfg>;
  ASSERT_TRUE((run_frames<Bench, F>(
      tb, frames,
      [&](const csgm::Runtime& rt) {
        tb.drv->width_i = rt.width;
        tb.drv->height_i = rt.height;
      },
      [&](const F& f) {
        for (const auto& a : f.lr)
          tb.src.push({a.word, a.conf, backward_flags(a.x, a.y, f.rt.width, f.rt.height, Cfg::StripeRows)});
      },
      [](const F& f) { return f.ordered.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("reorder", seed);
  size_t k = 0;
  for (const auto& f : frames)
    for (size_t i = 0; i < f.ordered.size(); ++i, ++k) {
      const auto& e = f.ordered[i];
      const OutBeat& g = tb.sink.received[k];
      sb.check("word", e.word, g.word, e.x, e.y);
      sb.check("conf", e.conf, g.conf, e.x, e.y);
      sb.check("flags", raster_flags(static_cast<int>(i), f.rt.width, f.rt.height), g.flags, e.x, e.y);
    }
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(ReorderRtl, kSizes);

}  // namespace
