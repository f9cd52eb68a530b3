// Stage `cost` for SAD configurations (cost = "sad"): window sum of absolute differences instead of
// the census Hamming distance (docs/fixed_point.md s3).  It takes the input beats directly (there is
// no census stage) and keeps CensusH rows of both grey images:
//   C(x, y, d) = (sum over window offsets (dx, dy) with (x+dx, y+dy) and (xr+dx, y+dy) inside the
//                 image of |I(x+dx, y+dy) - J(xr+dx, y+dy)|) >> SadShift,   xr = max(x - d, 0).
// A software option for the Census-vs-SAD comparison of the seed paper; the RTL implements census.
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct CostSadState {
  static constexpr int Rows = Cfg::CensusH;
  uint_t<8> left[Rows][Cfg::MaxWidth];
  uint_t<8> right[Rows][Cfg::MaxWidth];
  int framing_errors = 0;
};

template <class Cfg>
void cost_sad(stream<PixelBeat>& in, stream<CostTok<Cfg>>& out, const Runtime& rt, CostSadState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  constexpr int Rx = (Cfg::CensusW - 1) / 2, Ry = (Cfg::CensusH - 1) / 2, Rows = Cfg::CensusH,
                Cols = Cfg::CensusW, D = Cfg::MaxDisp;
  const int w = rt.width, h = rt.height, nd = rt.num_disp;
  st.framing_errors = 0;
  int wslot = 0;  // line-buffer row of row y (y mod Rows, by a counter)
sad_row_loop:
  for (int y = 0; y < h + Ry; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight + Ry)
    // window row j is image row y - 2Ry + j, in line-buffer row (wslot + 1 + j) mod Rows
    int slot[Rows];
  sad_slots:
    for (int j = 0; j < Rows; ++j) {
      CSGM_PRAGMA(HLS UNROLL)
      const int sj = wslot + 1 + j;
      slot[j] = sj >= Rows ? sj - Rows : sj;
    }
  sad_col_loop:
    for (int x = 0; x < w + Rx; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth + Rx)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      if (y < h && x < w) {
        const PixelBeat b = in.read();
        if (b.sof != (x == 0 && y == 0) || b.eol != (x == w - 1)) ++st.framing_errors;
        st.left[wslot][x] = b.left;
        st.right[wslot][x] = b.right;
      }
      // the output pixel (xo, yo) needs columns up to xo + Rx of the right image too: xr <= xo
      const int xo = x - Rx, yo = y - Ry;
      if (xo >= 0 && yo >= 0) {
        // constant bounds, masks for the window border and for d >= nd
        int acc[D];
      sad_init:
        for (int d = 0; d < D; ++d) {
          CSGM_PRAGMA(HLS UNROLL)
          acc[d] = 0;
        }
      sad_window_rows:
        for (int j = 0; j < Rows; ++j) {
          CSGM_PRAGMA(HLS UNROLL)
          const int yy = yo - Ry + j;
          const bool row_in = yy >= 0 && yy < h;
          const uint_t<8>* lrow = st.left[slot[j]];
          const uint_t<8>* rrow = st.right[slot[j]];
        sad_window_cols:
          for (int i = 0; i < Cols; ++i) {
            CSGM_PRAGMA(HLS UNROLL)
            const int xl = xo - Rx + i;
            const bool in_l = row_in && xl >= 0 && xl < w;
            const int lv = lrow[in_l ? xl : 0];
          sad_lanes:
            for (int d = 0; d < D; ++d) {
              CSGM_PRAGMA(HLS UNROLL)
              const int xr = (xo - d > 0 ? xo - d : 0) - Rx + i;
              const bool in_r = in_l && d < nd && xr >= 0 && xr < w;
              const int diff = lv - rrow[in_r ? xr : 0];
              acc[d] += in_r ? iabs(diff) : 0;
            }
          }
        }
        CostTok<Cfg> o;
      sad_out:
        for (int d = 0; d < D; ++d) {
          CSGM_PRAGMA(HLS UNROLL)
          o.c[d] = fit<8>(d < nd ? acc[d] >> Cfg::SadShift : 0);
        }
        o.grey = st.left[slot[Ry]][xo];
        o.cl = 0;  // no census words: the stripe buffer keeps C
        o.cr = 0;
        out.write(o);
      }
    }
    wslot = wslot + 1 == Rows ? 0 : wslot + 1;
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
