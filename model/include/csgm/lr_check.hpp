// Stage `lr_check`: right-view disparities from the same aggregated costs and the left-right
// consistency check (docs/fixed_point.md s8).  Works row by row in backward-pass order
// (x = W-1 .. 0).  A window of MaxDisp running minima slides with x: at pixel x, slot j holds the
// right pixel xr = x - j and takes S(x, j); slot 0 (xr = x) is then final and leaves, and the window
// shifts by one (the RTL has the same shift register).  A row is checked once it is complete (the
// RTL only waits D pixels; the values are the same).
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct LrCheckState {
  // two banks: row r is read into bank r & 1 while row r - 1 is checked and emitted from the other
  uint_t<16> word[2][Cfg::MaxWidth];
  uint_t<16> dint[2][Cfg::MaxWidth];
  uint_t<16> conf[2][Cfg::MaxWidth];
  uint_t<16> rdisp[2][Cfg::MaxWidth];  // final right-view disparity of each xr
  uint_t<16> ybank[2];
  uint_t<16> wbest[Cfg::MaxDisp];      // sliding window: running min of S((xr + j, y), j), xr = x - j
  uint_t<16> wdisp[Cfg::MaxDisp];      // its disparity
};

template <class Cfg>
void lr_check(stream<WtaTok<Cfg>>& in, stream<DispTok>& out, const Runtime& rt, LrCheckState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  const int w = rt.width, h = rt.height, nd = rt.num_disp;
  // one loop, one token in and one token out per slot: row r is taken in while row r - 1 (complete,
  // so every right-view disparity is final) is checked and emitted in the same backward order
  int row = 0, i = 0;
lr_slot_loop:
  for (long t = 0; t < static_cast<long>(h + 1) * w; ++t) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 64 max = (Cfg::MaxHeight + 1) * Cfg::MaxWidth)
    CSGM_PRAGMA(HLS PIPELINE II = 1)
    // no DEPENDENCE ... inter false on the two banks: at the bank switch the entry written last is
    // read one slot later (a true dependence at distance 1, docs/hls.md "II per stage")
    if (row >= 1) {
      const int b = (row - 1) & 1;
      const int x = w - 1 - i;
      int word = st.word[b][x];
      if (rt.lr_check && word != kDispInvalid) {
        const int d = st.dint[b][x];
        const int xr = x - d;
        if (xr < 0 || iabs(d - static_cast<int>(st.rdisp[b][xr])) > rt.lr_tol) word = kDispInvalid;
      }
      DispTok o;
      o.word = fit<16>(word);
      o.conf = st.conf[b][x];
      o.x = fit<16>(x);
      o.y = st.ybank[b];
      out.write(o);
    }
    if (row < h) {
      const int b = row & 1;
      if (i == 0) {
      lr_init:
        for (int j = 0; j < Cfg::MaxDisp; ++j) {
          st.wbest[j] = 0xFFFF;
          st.wdisp[j] = 0;
        }
      }
      const WtaTok<Cfg> tk = in.read();
      const int x = tk.x;
      st.ybank[b] = tk.y;
      st.word[b][x] = tk.word;
      st.dint[b][x] = tk.dint;
      st.conf[b][x] = tk.conf;
      // slot j is xr = x - j; d = j arrives in decreasing order for a fixed xr, so "<=" keeps the
      // lowest d on a tie
    lr_right_lanes:
      for (int j = 0; j < Cfg::MaxDisp; ++j) {
        CSGM_PRAGMA(HLS UNROLL)
        const uint_t<16> v = tk.s[j];
        const bool take = j < nd && v <= st.wbest[j];
        st.wbest[j] = take ? v : st.wbest[j];
        st.wdisp[j] = take ? static_cast<uint_t<16>>(j) : st.wdisp[j];
      }
      st.rdisp[b][x] = st.wdisp[0];  // xr = x is final
      // shift by one slot (constant bounds); slots from nd - 1 on restart empty
    lr_shift:
      for (int j = 0; j < Cfg::MaxDisp; ++j) {
        CSGM_PRAGMA(HLS UNROLL)
        const bool keep = j + 1 < nd;
        st.wbest[j] = keep ? st.wbest[j + 1 < Cfg::MaxDisp ? j + 1 : j] : static_cast<uint_t<16>>(0xFFFF);
        st.wdisp[j] = keep ? st.wdisp[j + 1 < Cfg::MaxDisp ? j + 1 : j] : static_cast<uint_t<16>>(0);
      }
    }
    if (++i == w) {
      i = 0;
      ++row;
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
