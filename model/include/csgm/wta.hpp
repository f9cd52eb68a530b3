// Stage `wta`: winner takes all with the tie rule "equal cost: lowest disparity wins", the
// uniqueness test, the confidence measure and the fixed-point parabola subpixel step
// (docs/fixed_point.md s7).
#pragma once

#include "csgm/runtime.hpp"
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

template <class Cfg>
inline WtaResult wta_pixel(const uint_t<16>* s, const Runtime& rt) {
  const int nd = rt.num_disp;
  // minimum, then its first (lowest) disparity: "equal cost: lowest disparity wins"
  int best = 0xFFFF;
wta_min:
  for (int d = 0; d < nd; ++d) best = imin(best, s[d]);
  int bd = 0;
wta_argmin:
  while (s[bd] != best) ++bd;
  // second best away from the winner's neighbours: |d - d*| >= 2
  int s2 = 0x10000;
wta_second_lo:
  for (int d = 0; d < bd - 1; ++d) s2 = imin(s2, s[d]);
wta_second_hi:
  for (int d = bd + 2; d < nd; ++d) s2 = imin(s2, s[d]);
  if (s2 == 0x10000) s2 = -1;  // empty set
  WtaResult r;
  r.dint = bd;
  r.conf = s2 < 0 ? 255 : (s2 == 0 ? 0 : (255 * (s2 - best)) / s2);
  const bool unique = rt.uniqueness == 0 || s2 < 0 || 100 * best <= (100 - rt.uniqueness) * s2;
  if (!unique) {
    r.word = kDispInvalid;
    return r;
  }
  int delta = 0;
  if (rt.subpixel && bd >= 1 && bd <= nd - 2) delta = subpixel_delta(s[bd - 1], best, s[bd + 1]);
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
