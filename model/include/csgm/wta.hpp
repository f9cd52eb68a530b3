// Stage `wta`: winner takes all with the tie rule "equal cost: lowest disparity wins", the
// uniqueness test, the confidence measure and the fixed-point parabola subpixel step
// (docs/fixed_point.md s7).
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

struct WtaResult {
  int dint;   // integer winner d*
  int word;   // 16*d* + delta, or kDispInvalid
  int conf;   // 0..255
};

/// Subpixel offset in 1/16 px from the costs left (a), at (c) and right (b) of the winner.
inline int subpixel_delta(int a, int c, int b) {
  const int den = a + b - 2 * c;  // >= 0 because c is the minimum
  if (den <= 0) return 0;
  const int diff = a - b;
  const int mag = (16 * iabs(diff) + den) / (2 * den);  // 0..8, round half up
  return diff > 0 ? mag : -mag;
}

template <class Cfg, class SumT>  // SumT: the AggTok field (AggCostW bits under HLS) or any unsigned word
inline WtaResult wta_pixel(const SumT* s, const Runtime& rt) {
  constexpr int D = Cfg::MaxDisp;
  constexpr int kNone = 0x10000;  // above every S (AggCostW <= 16)
  const int nd = rt.num_disp;
  // minimum and its first (lowest) disparity in one tree over all MaxDisp lanes, lanes d >= nd
  // masked: "equal cost: lowest disparity wins"
  int v[D];
wta_mask:
  for (int d = 0; d < D; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    v[d] = d < nd ? static_cast<int>(s[d]) : kNone;
  }
  int best = 0, bd = 0;
  tree_argmin<D>(v, best, bd);
  // second best away from the winner's neighbours: |d - d*| >= 2 (a second tree)
  int u[D];
wta_second_mask:
  for (int d = 0; d < D; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    u[d] = (d < bd - 1 || d > bd + 1) ? v[d] : kNone;
  }
  int s2 = tree_min<D>(u);
  if (s2 == kNone) s2 = -1;  // empty set
  WtaResult r;
  r.dint = bd;
  r.conf = s2 < 0 ? 255 : (s2 == 0 ? 0 : (255 * (s2 - best)) / s2);
  const bool unique = rt.uniqueness == 0 || s2 < 0 || 100 * best <= (100 - rt.uniqueness) * s2;
  if (!unique) {
    r.word = kDispInvalid;
    return r;
  }
  int delta = 0;
  const int left = s[bd >= 1 ? bd - 1 : 0], right = s[bd + 1 < D ? bd + 1 : D - 1];
  if (rt.subpixel && bd >= 1 && bd <= nd - 2) delta = subpixel_delta(left, best, right);
  r.word = 16 * bd + delta;
  return r;
}

template <class Cfg>
void wta(stream<AggTok<Cfg>>& in, stream<WtaTok<Cfg>>& out, const Runtime& rt) {
  CSGM_PRAGMA(HLS INLINE off)
  const long n = static_cast<long>(rt.width) * rt.height;
wta_pixel_loop:
  for (long i = 0; i < n; ++i) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 64 max = Cfg::MaxWidth * Cfg::MaxHeight)
    CSGM_PRAGMA(HLS PIPELINE II = 1)
    const AggTok<Cfg> t = in.read();
    const WtaResult r = wta_pixel<Cfg>(t.s, rt);
    WtaTok<Cfg> o;
    o.word = fit<16>(r.word);
    o.dint = fit<16>(r.dint);
    o.conf = fit<16>(r.conf);
  wta_copy:
    for (int d = 0; d < Cfg::MaxDisp; ++d) o.s[d] = t.s[d];
    o.x = t.x;
    o.y = t.y;
    out.write(o);
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
