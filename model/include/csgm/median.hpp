// Stage `median`: 3x3 median of the (filled) disparity words, replicate border, the invalid marker
// sorting as the largest value (docs/fixed_point.md s10).  Raster in, raster out (the output beats),
// two line buffers.
#pragma once

#include "csgm/runtime_kernel.hpp"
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
  // the 3x3 window as a shift register: win[r][c] = row yo - 1 + r, column xo - 1 + c (clamped)
  int win[3][3];
};

template <class Cfg>
void median(stream<DispTok>& in, stream<OutBeat>& out, const Runtime& rt, MedianState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.rows complete dim = 1)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.win complete dim = 0)
  const int w = rt.width, h = rt.height;
  // one loop over (h + 1) x (w + 1) slots: slot (y, x) takes pixel (x, y) in and emits (x-1, y-1),
  // whose window reaches (x, y) (clamped); the extra row and column flush the bottom and right edges
  int wslot = 0;  // line-buffer row of row y (y mod 3, by a counter)
median_row_loop:
  for (int y = 0; y <= h; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight + 1)
    const int s1 = wslot == 0 ? 2 : wslot - 1;  // row y - 1
    const int s2 = s1 == 0 ? 2 : s1 - 1;        // row y - 2
  median_col_loop:
    for (int x = 0; x <= w; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth + 1)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      // row y is written, rows y - 1 and y - 2 are read, each at column x: one access per memory
      CSGM_PRAGMA(HLS DEPENDENCE variable = st.rows inter false)
      // the new window column (rows yo - 1, yo, yo + 1 with yo = y - 1, clamped to the image):
      // row y - 2 (or y - 1 at the top), row y - 1, row y (or y - 1 below the bottom)
      int top = 0, mid = 0, bot = 0;
      if (x < w) {
        mid = st.rows[s1][x];
        top = y >= 2 ? static_cast<int>(st.rows[s2][x]) : mid;
        bot = mid;
      }
      if (y < h && x < w) {
        const DispTok t = in.read();
        st.rows[wslot][x] = t.word;
        bot = t.word;
        if (!rt.median) {
          OutBeat b;
          b.disp = t.word;
          b.sof = x == 0 && y == 0;
          b.eol = x == w - 1;
          out.write(b);
        }
      }
      // shift; at x = 0 the column fills the whole window (left clamp), at x = w the last column
      // repeats (right clamp)
    median_shift:
      for (int r = 0; r < 3; ++r) {
        CSGM_PRAGMA(HLS UNROLL)
        const int v = r == 0 ? top : (r == 1 ? mid : bot);
        const int nv = x < w ? v : st.win[r][2];
        st.win[r][0] = x == 0 ? nv : st.win[r][1];
        st.win[r][1] = x == 0 ? nv : st.win[r][2];
        st.win[r][2] = nv;
      }
      if (!rt.median || y == 0 || x == 0) continue;
      const int yo = y - 1, xo = x - 1;
      int p[9] = {st.win[0][0], st.win[0][1], st.win[0][2], st.win[1][0], st.win[1][1],
                  st.win[1][2], st.win[2][0], st.win[2][1], st.win[2][2]};
      OutBeat o;
      o.disp = fit<16>(median9(p));
      o.sof = xo == 0 && yo == 0;
      o.eol = xo == w - 1;
      out.write(o);
    }
    wslot = wslot == 2 ? 0 : wslot + 1;
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
