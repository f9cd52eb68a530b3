// Stage `sgm_path`: one SGM path unit, one direction, one pixel, all disparities
// (docs/fixed_point.md s4).  The aggregate stage instantiates one unit per direction; the RTL module
// csgm_sgm_path is the same unit.
#pragma once

#include "csgm/hw_types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

/// Directions: travel vector r = (dx, dy); the predecessor of p is p - r.
enum class Dir : int {
  LR = 0,  // (+1,  0) from (x-1, y)    forward
  TL = 1,  // (+1, +1) from (x-1, y-1)  forward
  T = 2,   // ( 0, +1) from (x,   y-1)  forward
  TR = 3,  // (-1, +1) from (x+1, y-1)  forward
  RL = 4,  // (-1,  0) from (x+1, y)    backward
  BR = 5,  // (-1, -1) from (x+1, y+1)  backward
  B = 6,   // ( 0, -1) from (x,   y+1)  backward
  BL = 7,  // (+1, -1) from (x-1, y+1)  backward
};
constexpr int kDirDx[8] = {+1, +1, 0, -1, -1, -1, 0, +1};
constexpr int kDirDy[8] = {0, +1, +1, +1, 0, -1, -1, -1};
constexpr const char* kDirName[8] = {"LR", "TL", "T", "TR", "RL", "BR", "B", "BL"};
inline constexpr bool dir_is_forward(Dir d) { return static_cast<int>(d) < 4; }
/// Directions used with 4 paths: LR, T, RL, B.
inline constexpr bool dir_used(Dir d, int num_paths) {
  return num_paths == 8 || d == Dir::LR || d == Dir::T || d == Dir::RL || d == Dir::B;
}

/// Path cost vector with one sentinel lane on each side, so the d-1 / d+1 neighbours of the edge
/// lanes never win (the sentinel exceeds every reachable m + P2).
template <class Cfg>
struct PathVec {
  static constexpr int Sentinel = 0x3FFF;
  static_assert(((1 << Cfg::PathCostW) - 1) + Cfg::P2Max < Sentinel, "sentinel above m + P2");
  int16_t l[Cfg::MaxDisp + 2];
  int16_t min;
  // grey value of the pixel this vector belongs to: the aggregate stage stores it with the vector
  // in the path line buffers, so the successor's adaptive P2 comes from the same memory read as
  // the vector (one read per line-buffer memory per pixel); sgm_path() leaves it alone
  uint_t<8> grey;
};

/// P2 of a step from q to p: p2_adaptive ? max(P1, P2 / max(1, |I(p) - I(q)|)) : P2.
struct P2Table {
  uint_t<16> p2e[256];
  void build(int p1, int p2, bool adaptive) {
  p2_table_loop:
    for (int k = 0; k < 256; ++k) {
      const int v = adaptive ? imax(p1, p2 / imax(1, k)) : p2;
      p2e[k] = fit<16>(v);
    }
  }
  /// The entry as int (so `cond ? at(k) : 0` has one type under ap_uint too).
  int at(int k) const { return static_cast<int>(p2e[k]); }
};

/// One path step: out = L_r(p, .) from prev = L_r(p - r, .), or out = C(p, .) at a path start.
/// out.min is min_d out.l[d].  All MaxDisp lanes are computed (constant bounds, one lane per
/// disparity unit); lanes d >= nd are masked to the sentinel, so they never win a neighbour's
/// min and never the minimum (a tree of log2(MaxDisp) levels: the LR / RL recurrence carries
/// out.min into the next pixel).
template <class Cfg, class CostT>  // CostT: the cost token's field (CostW bits under HLS) or the stripe buffer's word
inline void sgm_path(const CostT* cost, const PathVec<Cfg>& prev, bool valid, int p1, int p2e, int nd,
                     PathVec<Cfg>& out) {
  constexpr int D = Cfg::MaxDisp;
  const int16_t sentinel = PathVec<Cfg>::Sentinel;
  // 16-bit lane arithmetic (every value is below 2^14, docs/fixed_point.md s4), so a vectorising
  // compiler keeps 16-bit lanes
  const int16_t* q = prev.l + 1;
  const int16_t m = prev.min;
  const int16_t pen1 = static_cast<int16_t>(p1);
  const int16_t jump = static_cast<int16_t>(prev.min + p2e);
  int16_t v[D];
path_lanes:
  for (int d = 0; d < D; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    const int16_t c = static_cast<int16_t>(cost[d]);
    const int16_t lo = q[d - 1] < q[d + 1] ? q[d - 1] : q[d + 1];
    const int16_t nb = static_cast<int16_t>(lo + pen1);
    int16_t u = q[d] < nb ? q[d] : nb;
    u = u < jump ? u : jump;
    const int16_t step = static_cast<int16_t>(c + static_cast<int16_t>(u - m));
    v[d] = d >= nd ? sentinel : (valid ? step : c);
  }
  out.l[0] = sentinel;
  out.l[D + 1] = sentinel;
path_store:
  for (int d = 0; d < D; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    out.l[d + 1] = v[d];
  }
  out.min = tree_min<D>(v);
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
