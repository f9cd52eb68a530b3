// Stage `median`: 3x3 median of the (filled) disparity words, replicate border, the invalid marker
// sorting as the largest value (docs/fixed_point.md s10).  Raster in, raster out (the output beats),
// two line buffers.
#pragma once

#include "csgm/runtime.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

/// Median of nine by a 19 compare-exchange network (the hardware does the same network).
inline int median9(int p[9]) {
  auto cx = [&p](int i, int j) {
    const int a = p[i], b = p[j];
    p[i] = a < b ? a : b;
    p[j] = a < b ? b : a;
  };
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 1); cx(3, 4); cx(6, 7);
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 3); cx(5, 8); cx(4, 7);
  cx(3, 6); cx(1, 4); cx(2, 5);
  cx(4, 7); cx(4, 2); cx(6, 4);
  cx(4, 2);
  return p[4];
}

template <class Cfg>
struct MedianState {
  uint_t<16> rows[3][Cfg::MaxWidth];
};

template <class Cfg>
void median(stream<DispTok>& in, stream<OutBeat>& out, const Runtime& rt, MedianState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.rows complete dim = 1)
  const int w = rt.width, h = rt.height;
  // one loop over (h + 1) x (w + 1) slots: slot (y, x) takes pixel (x, y) in and emits (x-1, y-1),
  // whose window reaches (x, y) (clamped); the extra row and column flush the bottom and right edges
median_row_loop:
  for (int y = 0; y <= h; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight + 1)
  median_col_loop:
    for (int x = 0; x <= w; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth + 1)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      if (y < h && x < w) {
        const DispTok t = in.read();
        st.rows[y % 3][x] = t.word;
        if (!rt.median) {
          OutBeat b;
          b.disp = t.word;
          b.sof = x == 0 && y == 0;
          b.eol = x == w - 1;
          out.write(b);
        }
      }
      if (!rt.median || y == 0 || x == 0) continue;
      const int yo = y - 1, xo = x - 1;
      const int ya = imax(yo - 1, 0), yb = imin(yo + 1, h - 1);
      const int xa = imax(xo - 1, 0), xb = imin(xo + 1, w - 1);
      const uint_t<16>* ra = st.rows[ya % 3];
      const uint_t<16>* ro = st.rows[yo % 3];
      const uint_t<16>* rb = st.rows[yb % 3];
      int p[9] = {static_cast<int>(ra[xa]), static_cast<int>(ra[xo]), static_cast<int>(ra[xb]),
                  static_cast<int>(ro[xa]), static_cast<int>(ro[xo]), static_cast<int>(ro[xb]),
                  static_cast<int>(rb[xa]), static_cast<int>(rb[xo]), static_cast<int>(rb[xb])};
      OutBeat o;
      o.disp = fit<16>(median9(p));
      o.sof = xo == 0 && yo == 0;
      o.eol = xo == w - 1;
      out.write(o);
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
