// LrCheckFoldRtl: csgm_lr_check_fold (lane folding, issue 14) against csgm::lr_check, bit for bit
// on every output word (word, confidence, flags, in csgm_lr_check's order), fed with the beat
// stream of F = MaxDisp / Lanes beats per pixel (beat g: S of d = g*Lanes .. g*Lanes + Lanes - 1,
// the pixel's word, d*, confidence, x, flags repeated).
//   MatchesModel: the model's WTA tokens of random pairs (three frames, the first two back to back).
//   Synthetic:    random tokens with S from a narrow range (many ties in the right view), random d*
//                 (x - d* < 0 near the left border), invalid words, garbage in lanes d >= num_disp,
//                 num_disp below MaxDisp (also inside a lane group), lr_check on and off, random
//                 tolerances; frames back to back, runtime values changed after a drain; without
//                 stalls one beat per cycle (the input waits only for the flush steps).
// Built per configuration by csgm_rtl_test_cfg (testbench/rtl/CMakeLists.txt: t_l4, t_l8q and,
// F = 1, small); test names prefixed with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include CSGM_TEST_TOP_HEADER
#include "bits.hpp"
#include "csgm/lr_check.hpp"
#include "csgm_test_env.hpp"
#include "frame_runner.hpp"
#include "stage_bench.hpp"
#include "stage_test.hpp"

namespace {

using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
using namespace csgm::rtl;
constexpr int D = Cfg::MaxDisp, A = Cfg::AggCostW, L = Cfg::Lanes, F = Cfg::MaxDisp / Cfg::Lanes;
static_assert(F == Cfg::LaneGroups, "LaneGroups = MaxDisp / Lanes");

struct InBeat {
  int word = 0, dint = 0, conf = 0, x = 0, flags = 0;
  int s[L] = {};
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
        for (int i = 0; i < L; ++i) set_bits(t.in_s_i, i * A, A, b.s[i]);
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

/// The F beats of one WTA token.
void push_pixel(Bench& tb, const csgm::WtaTok<Cfg>& a, int flags) {
  for (int g = 0; g < F; ++g) {
    InBeat b;
    b.word = a.word;
    b.dint = a.dint;
    b.conf = a.conf;
    b.x = a.x;
    b.flags = flags;
    for (int i = 0; i < L; ++i) b.s[i] = a.s[g * L + i];
    tb.src.push(b);
  }
}

void set_runtime(Bench& tb, const csgm::Runtime& rt) {
  tb.drv->num_disp_i = rt.num_disp;
  tb.drv->lr_check_i = rt.lr_check;
  tb.drv->lr_tol_i = rt.lr_tol;
}

const auto kSizes = stage_sizes<Cfg>();
class LrCheckFoldRtl : public StageTest {};

TEST_P(LrCheckFoldRtl, MatchesModel) {
  Bench tb = make_bench(seed, st);
  auto frames = three_model_frames<Cfg>(sz.w, sz.h, seed);
  using Fr = ModelFrame<Cfg>;
  ASSERT_TRUE((run_frames<Bench, Fr>(
      tb, frames, [&](const csgm::Runtime& rt) { set_runtime(tb, rt); },
      [&](const Fr& f) {
        for (const auto& a : f.wta)
          push_pixel(tb, a, backward_flags(a.x, a.y, f.rt.width, f.rt.height, Cfg::StripeRows));
      },
      [](const Fr& f) { return f.lr.size(); })))
      << "timeout or extra beats: " << tb.sink.received.size();
  Scoreboard sb("lr_check_fold", seed);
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

struct SynFrame {
  csgm::Runtime rt;
  bool drain_before = false;  // runtime values change only on an idle stage
  std::vector<csgm::WtaTok<Cfg>> in;
  std::vector<int> flags;
  std::vector<csgm::DispTok> exp;
};

/// Random WTA tokens of a w x h frame in backward-pass order (per stripe, rows bottom to top, each
/// row right to left) and the model's output on them.
SynFrame make_syn(std::mt19937_64& rng, int w, int h, int nd, bool lr, int tol, bool drain) {
  SynFrame f;
  f.rt.width = w;
  f.rt.height = h;
  f.rt.num_disp = nd;
  f.rt.lr_check = lr;
  f.rt.lr_tol = tol;
  f.drain_before = drain;
  const int amax = (1 << A) - 1;
  for (int k = 0; k * Cfg::StripeRows < h; ++k) {
    const int top = k * Cfg::StripeRows, bot = std::min(h, top + Cfg::StripeRows) - 1;
    for (int y = bot; y >= top; --y)
      for (int x = w - 1; x >= 0; --x) {
        csgm::WtaTok<Cfg> t{};
        const bool wide = rng() % 4 == 0;  // mostly S in 0..3: ties in the right view
        for (int d = 0; d < D; ++d) t.s[d] = static_cast<int>(wide ? rng() % (amax + 1) : rng() % 4);
        const int dint = static_cast<int>(rng() % static_cast<unsigned>(nd));
        t.dint = dint;
        t.word = rng() % 8 == 0 ? 0xFFFF : dint * 16 + static_cast<int>(rng() % 16);
        t.conf = static_cast<int>(rng() % 256);
        t.x = x;
        t.y = y;
        f.in.push_back(t);
        f.flags.push_back(backward_flags(x, y, w, h, Cfg::StripeRows));
      }
  }
  csgm::stream<csgm::WtaTok<Cfg>> in;
  csgm::stream<csgm::DispTok> out;
  for (const auto& t : f.in) in.write(t);
  auto st = std::make_unique<csgm::LrCheckState<Cfg>>();
  csgm::lr_check<Cfg>(in, out, f.rt, *st);
  while (!out.empty()) f.exp.push_back(out.read());
  return f;
}

TEST_P(LrCheckFoldRtl, Synthetic) {
  Bench tb = make_bench(seed, st);
  std::mt19937_64 rng(seed);
  const int w = sz.w, h = std::min(sz.h, 12), w2 = sz.w == 37 ? 23 : 37;
  const int tol = 1 + static_cast<int>(rng() % 3);
  // back-to-back frames share the runtime values (they change only after a drain)
  std::vector<SynFrame> frames = {
      make_syn(rng, w, h, D, true, 0, false),
      make_syn(rng, w, h, D, true, 0, false),
      make_syn(rng, w2, 9, D - Cfg::DispStep, true, tol, true),
      make_syn(rng, w2, 9, D - Cfg::DispStep, true, tol, false),
      make_syn(rng, w, 5, 6, true, static_cast<int>(rng() % 16), true),  // inside a lane group
      make_syn(rng, w, h, 6, false, 0, true),                           // lr_check off
      make_syn(rng, 7, 3, 6, false, 0, false),
  };
  size_t n = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (i == 0 || frames[i].drain_before) {
      if (i > 0) {
        ASSERT_TRUE(tb.run_to(n)) << "timeout before frame " << i;
        for (int c = 0; c < 20; ++c) tb.drv.tick();
      }
      set_runtime(tb, frames[i].rt);
      if (i == 0) tb.drv.reset();
    }
    for (size_t p = 0; p < frames[i].in.size(); ++p) push_pixel(tb, frames[i].in[p], frames[i].flags[p]);
    n += frames[i].exp.size();
  }
  ASSERT_TRUE(tb.run_to(n)) << "timeout: " << tb.sink.received.size() << " of " << n;
  for (int c = 0; c < 50; ++c) tb.drv.tick();
  Scoreboard sb("lr_check_fold", seed);
  sb.check_count("output words", static_cast<long long>(n), static_cast<long long>(tb.sink.received.size()));
  size_t k = 0;
  long invalidated = 0, kept = 0;
  for (const auto& f : frames)
    for (size_t i = 0; i < f.exp.size() && k < tb.sink.received.size(); ++i, ++k) {
      const auto& e = f.exp[i];
      const OutBeat& g = tb.sink.received[k];
      sb.check("word", e.word, g.word, e.x, e.y);
      sb.check("conf", e.conf, g.conf, e.x, e.y);
      sb.check("flags", backward_flags(e.x, e.y, f.rt.width, f.rt.height, Cfg::StripeRows), g.flags, e.x, e.y);
      invalidated += e.word == 0xFFFF && f.in[i].word != 0xFFFF;
      kept += e.word != 0xFFFF;
    }
  EXPECT_EQ(tb.drv.error_count(), 0u);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
  EXPECT_GT(invalidated, 0) << "the check never fired: a weak test";
  EXPECT_GT(kept, 0) << "the check never passed a word: a weak test";
  if (st.idle == 0 && st.backpressure == 0) {
    // one beat per cycle sustained: the input waits only for the MaxDisp-1 flush steps of a frame
    // that another one follows back to back (frames 0, 2 and 5)
    EXPECT_EQ(tb.src.stall_cycles(), static_cast<uint64_t>(3 * (D - 1)));
  }
}

CSGM_STAGE_SUITE(LrCheckFoldRtl, kSizes);

}  // namespace
