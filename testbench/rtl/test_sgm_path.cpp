// SgmPathRtl: the combinational path unit csgm_sgm_path against csgm::sgm_path (small
// configuration) on random vectors, and the hand-worked step of docs/fixed_point.md s4.
#include <gtest/gtest.h>

#include <random>

#include "Vcsgm_sgm_path_small.h"
#include "bits.hpp"
#include "csgm/sgm_path.hpp"
#include "csgm_params.hpp"
#include "csgm_test_env.hpp"
#include <memory>
#include "scoreboard.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_sgm_path_small;
using namespace csgm::rtl;

/// The unit is combinational: a context and the model, no clock.
struct Unit {
  Unit() : ctx(new VerilatedContext), top(new Top(ctx.get(), "top")) {}
  ~Unit() { top->final(); }
  Top& operator*() { return *top; }
  Top* operator->() { return top.get(); }
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<Top> top;
};
constexpr int D = Cfg::MaxDisp, PW = Cfg::PathCostW;

struct Step {
  uint8_t cost[D];
  csgm::PathVec<Cfg> prev;
  bool valid;
  int p1, p2e, nd;
};

/// Drive one step through the RTL unit and the model; compare every active lane and the minimum.
void check_step(Top& t, const Step& s, Scoreboard& sb, int index) {
  for (int d = 0; d < D; ++d) {
    set_bits(t.cost_i, d * Cfg::CostW, Cfg::CostW, s.cost[d]);
    set_bits(t.prev_i, d * PW, PW, static_cast<uint64_t>(s.prev.l[d + 1]));
  }
  t.prev_min_i = static_cast<uint16_t>(s.prev.min);
  t.lane_base_i = 0;  // the unit of every lane (lane folding: csgm_aggregate's suites of t_l4, t_l8q)
  t.nb_lo_i = 0;
  t.nb_hi_i = 0;
  t.valid_i = s.valid;
  t.p1_i = s.p1;
  t.p2e_i = s.p2e;
  t.num_disp_i = s.nd;
  t.eval();
  csgm::PathVec<Cfg> out{};
  csgm::sgm_path<Cfg>(s.cost, s.prev, s.valid, s.p1, s.p2e, s.nd, out);
  for (int d = 0; d < s.nd; ++d)
    sb.check("L", out.l[d + 1], static_cast<long long>(get_bits(t.l_o, d * PW, PW)), index, 0, d);
  sb.check("min", out.min, t.min_o, index, 0);
}

TEST(SgmPathRtl, RandomStepsMatchModel) {
  const uint64_t seed = csgm::test::seed();
  std::mt19937_64 rng(seed);
  Unit drv;
  Scoreboard sb("sgm_path", seed);
  for (int n = 0; n < 20000; ++n) {
    Step s{};
    s.nd = Cfg::DispStep * (1 + static_cast<int>(rng() % (D / Cfg::DispStep)));
    s.p1 = static_cast<int>(rng() % 60);
    const int p2 = s.p1 + static_cast<int>(rng() % (Cfg::P2Max - s.p1 + 1));
    s.p2e = (rng() % 2) ? p2 : std::max(s.p1, p2 / std::max(1, static_cast<int>(rng() % 256)));
    s.valid = rng() % 8 != 0;
    for (int d = 0; d < D; ++d) s.cost[d] = static_cast<uint8_t>(rng() % (Cfg::CostMax + 1));
    // a reachable previous vector: costs of a previous step bounded by CostMax + P2
    const int top = Cfg::CostMax + s.p2e;
    const int base = static_cast<int>(rng() % (top + 1));
    int mn = 0x3FFF;
    for (int d = 0; d < D; ++d) {
      int v = (rng() % 4 == 0) ? static_cast<int>(rng() % (top + 1)) : std::min(top, base + static_cast<int>(rng() % 40));
      s.prev.l[d + 1] = static_cast<int16_t>(v);
      if (d < s.nd) mn = std::min(mn, v);
    }
    // the model's vectors carry sentinels left of lane 0 and right of lane nd-1
    s.prev.l[0] = s.prev.l[s.nd + 1] = csgm::PathVec<Cfg>::Sentinel;
    s.prev.min = static_cast<int16_t>(mn);
    check_step(*drv, s, sb, n);
  }
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

/// docs/fixed_point.md s4 by hand: D = 4, P1 = 2, P2e = 5, L(q) = {3, 9, 1, 7}, C = {1, 2, 3, 4}:
/// m = 1; d0: min(3, 9+2, 1+5) = 3 -> 1+3-1 = 3; d1: min(9, 3+2, 1+2, 6) = 3 -> 2+3-1 = 4;
/// d2: min(1, 9+2, 7+2, 6) = 1 -> 3+1-1 = 3; d3: min(7, 1+2, 6) = 3 -> 4+3-1 = 6.
TEST(SgmPathRtl, HandWorkedStep) {
  Unit drv;
  Step s{};
  s.nd = 4;
  s.p1 = 2;
  s.p2e = 5;
  s.valid = true;
  const int lq[4] = {3, 9, 1, 7}, c[4] = {1, 2, 3, 4};
  for (int d = 0; d < D; ++d) {
    s.cost[d] = d < 4 ? c[d] : 0;
    s.prev.l[d + 1] = d < 4 ? lq[d] : 0;
  }
  s.prev.min = 1;
  s.prev.l[0] = s.prev.l[5] = csgm::PathVec<Cfg>::Sentinel;
  Scoreboard sb("sgm_path", 0);
  check_step(*drv, s, sb, 0);
  EXPECT_TRUE(sb.ok()) << sb.first();
  const int want[4] = {3, 4, 3, 6};
  for (int d = 0; d < 4; ++d) EXPECT_EQ(static_cast<int>(get_bits(drv->l_o, d * PW, PW)), want[d]) << "d=" << d;
  EXPECT_EQ(drv->min_o, 3);
  // a path start takes the cost itself
  s.valid = false;
  check_step(*drv, s, sb, 1);
  for (int d = 0; d < 4; ++d) EXPECT_EQ(static_cast<int>(get_bits(drv->l_o, d * PW, PW)), c[d]);
  EXPECT_TRUE(sb.ok()) << sb.first();
}

}  // namespace
