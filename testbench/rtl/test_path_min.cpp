// PathMinRtl: csgm_path_min (the folded LR / RL minimum, decoupled from the vector step) against
// csgm::sgm_path on chains of random path steps (t_l4, t_l8q: 4 and 2 beats per pixel), fed beat by
// beat as csgm_aggregate feeds it, back to back and with gaps.  The costs are drawn per lane at
// random, so the minimum often comes from a neighbour across a group's edge (the case the unit
// forms at the path stage rather than as the beat enters), which real images rarely produce.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include CSGM_TEST_TOP_HEADER
#include "bits.hpp"
#include "csgm/sgm_path.hpp"
#include "csgm_params.hpp"
#include "csgm_test_env.hpp"
#include "scoreboard.hpp"

namespace {

using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;
using namespace csgm::rtl;
constexpr int D = Cfg::MaxDisp, L = Cfg::Lanes, F = Cfg::LaneGroups, PW = Cfg::PathCostW, CW = Cfg::CostW;

struct Unit {
  Unit() : ctx(new VerilatedContext), top(new Top(ctx.get(), "top")) {}
  ~Unit() { top->final(); }
  void tick() {
    top->clk_i = 0;
    top->eval();
    top->clk_i = 1;
    top->eval();
  }
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<Top> top;
};

struct Pixel {
  uint8_t cost[D];
  bool valid;
  int p2e;
};

/// Run `steps` pixels of one path (a restart every `len` pixels) through the unit and the model;
/// `gap` (0..255): chance in 256 of an idle cycle between beats.
void run_chain(uint64_t seed, int nd, int p1, int len, int gap, int steps, Scoreboard& sb) {
  std::mt19937_64 rng(seed);
  Unit u;
  Top& t = *u.top;
  t.num_disp_i = nd;
  t.p1_i = p1;
  t.la_en_i = 0;
  t.st_en_i = 0;
  u.tick();
  csgm::PathVec<Cfg> prev{}, cur{};
  for (int d = 0; d < D + 2; ++d) prev.l[d] = 0;
  prev.min = 0;
  // the beat at the path stage (the one that entered in the previous cycle), and the model's
  // minimum of its pixel
  struct Stage {
    bool pending = false;
    int g = 0, pixel = 0, want = 0;
    Pixel px{};
    csgm::PathVec<Cfg> prev{};
  } st;
  // one cycle: `enter` (beat g of pixel p with its predecessor vector) or nothing enters; the
  // pending beat completes.  After the clock, the minimum of a completed pixel is checked.
  auto cycle = [&](bool enter, int g, const Pixel& px, const csgm::PathVec<Cfg>& pv, int p, int want) {
    t.la_en_i = enter;
    if (enter) {
      t.la_g_i = g;
      for (int i = 0; i < L; ++i) {
        set_bits(t.la_cost_i, i * CW, CW, px.cost[g * L + i]);
        set_bits(t.la_prev_i, i * PW, PW, static_cast<uint64_t>(pv.l[g * L + i + 1]) & ((1u << PW) - 1));
      }
      t.la_lo_i = g >= 1 ? pv.l[g * L] & ((1 << PW) - 1) : 0;
      t.la_hi_i = g + 1 < F ? pv.l[g * L + L + 1] & ((1 << PW) - 1) : 0;
    }
    t.st_en_i = st.pending;
    t.st_g_i = st.g;
    t.st_c_top_i = st.px.cost[L - 1];
    t.st_hi_i = st.prev.l[L + 1] & ((1 << PW) - 1);
    t.st_valid_i = st.px.valid;
    t.p2e_i = st.px.p2e;
    u.tick();
    if (st.pending && st.g == F - 1) sb.check("m", st.want, t.m_o, st.pixel, 0);
    st.pending = enter;
    if (enter) {
      st.g = g;
      st.px = px;
      st.prev = pv;
      st.pixel = p;
      st.want = want;
    }
  };
  for (int p = 0; p < steps; ++p) {
    Pixel px{};
    px.valid = p % len != 0;
    const int p2 = p1 + static_cast<int>(rng() % (Cfg::P2Max - p1 + 1));
    px.p2e = (rng() % 2) ? p2 : std::max(p1, p2 / std::max(1, static_cast<int>(rng() % 64)));
    const bool flat = rng() % 4 == 0;   // a low-contrast pixel: costs in a narrow band
    const int lo = static_cast<int>(rng() % (Cfg::CostMax + 1));
    for (int d = 0; d < D; ++d)
      px.cost[d] = static_cast<uint8_t>(flat ? std::min(Cfg::CostMax, lo + static_cast<int>(rng() % 4))
                                             : static_cast<int>(rng() % (Cfg::CostMax + 1)));
    csgm::sgm_path<Cfg>(px.cost, prev, px.valid, p1, px.p2e, nd, cur);
    for (int g = 0; g < F; ++g) {
      while (gap && static_cast<int>(rng() % 256) < gap) cycle(false, 0, px, prev, p, cur.min);
      cycle(true, g, px, prev, p, cur.min);
    }
    prev = cur;
  }
  cycle(false, 0, Pixel{}, prev, steps, 0);   // the last beat completes
}

class PathMinRtl : public ::testing::TestWithParam<int> {};

TEST_P(PathMinRtl, ChainsMatchModel) {
  const uint64_t seed = csgm::test::seed() + static_cast<uint64_t>(GetParam());
  std::mt19937_64 rng(seed);
  Scoreboard sb("path_min", seed);
  for (int c = 0; c < 40; ++c) {
    const int nd = Cfg::DispStep * (1 + static_cast<int>(rng() % (D / Cfg::DispStep)));
    const int p1 = static_cast<int>(rng() % 40);
    run_chain(rng(), nd, p1, 2 + static_cast<int>(rng() % 30), GetParam(), 300, sb);
  }
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

// the gap chance in 256: back to back, and with idle cycles between beats
INSTANTIATE_TEST_SUITE_P(Gaps, PathMinRtl, ::testing::Values(0, 40, 200));

}  // namespace
