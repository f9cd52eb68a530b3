// LrCheckRtl: csgm_lr_check_fold at F = 1 (the LR check of every core; small configuration) against
// csgm::lr_check on the model's WTA tokens.
#include <gtest/gtest.h>

#include "Vcsgm_lr_check_fold_small.h"
#include "bits.hpp"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_lr_check_fold_small;
using namespace csgm::rtl;
constexpr int D = Cfg::MaxDisp, A = Cfg::AggCostW;

struct InBeat {
  int word = 0, dint = 0, conf = 0, x = 0, flags = 0;
  int s[D] = {};
};
struct OutBeat {
  int word = 0, conf = 0, flags = 0;
};
using Bench = StageBench<Top, InBeat, OutBeat>;

Bench make_bench(uint64_t seed, const Stalls& st) {
  return Bench(
      [](Top& t, bool v, const InBeat& b) {
        t.in_valid_i = v;
        t.in_word_i = b.word;
        t.in_dint_i = b.dint;
        t.in_conf_i = b.conf;
        t.in_x_i = b.x;
        t.in_flags_i = b.flags;
        for (int d = 0; d < D; ++d) set_bits(t.in_s_i, d * A, A, b.s[d]);
      },
      [](Top& t) { return t.in_ready_o != 0; }, [](Top& t, bool r) { t.out_ready_i = r; },
      [](Top& t, OutBeat& b) {
        b.word = t.out_word_o;
        b.conf = t.out_conf_o;
        b.flags = t.out_flags_o;
        return t.out_valid_o != 0;
      },
      seed, st);
}

const auto kSizes = stage_sizes<Cfg>();
class LrCheckRtl : public StageTest {};

TEST_P(LrCheckRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using F = ModelFrame<Cfg>;
  ASSERT_TRUE((run_frames<Bench, F>(
      tb, frames,
      [&](const csgm::Runtime& rt) {
        tb.drv->num_disp_i = rt.num_disp;
        tb.drv->lr_check_i = rt.lr_check;
        tb.drv->lr_tol_i = rt.lr_tol;
      },
      [&](const F& f) {
        for (const auto& a : f.wta) {
          InBeat b;
          b.word = a.word;
          b.dint = a.dint;
          b.conf = a.conf;
          b.x = a.x;
          b.flags = backward_flags(a.x, a.y, f.rt.width, f.rt.height, Cfg::StripeRows);
          for (int d = 0; d < D; ++d) b.s[d] = a.s[d];
          tb.src.push(b);
        }
      },
      [](const F& f) { return f.lr.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("lr_check", seed);
  size_t k = 0;
  long invalidated = 0;
  for (const auto& f : frames)
    for (size_t i = 0; i < f.lr.size(); ++i, ++k) {
      const auto& e = f.lr[i];
      const OutBeat& g = tb.sink.received[k];
      sb.check("word", e.word, g.word, e.x, e.y);
      sb.check("conf", e.conf, g.conf, e.x, e.y);
      sb.check("flags", backward_flags(e.x, e.y, f.rt.width, f.rt.height, Cfg::StripeRows), g.flags, e.x, e.y);
      invalidated += e.word == 0xFFFF && f.wta[i].word != 0xFFFF;
    }
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
  if (sz.w > 8) {
    EXPECT_GT(invalidated, 0) << "the check never fired: a weak test";
  }
}

CSGM_STAGE_SUITE(LrCheckRtl, kSizes);

}  // namespace
