// Stage `census`: census transform of the left and right grey images (docs/fixed_point.md s2).
// Streaming: one PixelBeat in, one CensusTok out, raster order; the output of pixel (x, y) leaves
// once (x + rx, y + ry) has arrived (rows past the bottom and columns past the right edge are
// flushed by the same loop without input).
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct CensusState {
  static constexpr int Rows = Cfg::CensusH;  // circular window of rows, the newest included
  static constexpr int Cols = Cfg::CensusW;
  uint_t<8> left[Rows][Cfg::MaxWidth];
  uint_t<8> right[Rows][Cfg::MaxWidth];
  // the census windows as shift registers: column i holds image column x - (CensusW-1) + i of the
  // rows y - (CensusH-1) .. y (slot x of the loop), row j of the window = row y - (CensusH-1) + j
  uint_t<8> lwin[Rows][Cols];
  uint_t<8> rwin[Rows][Cols];
  int framing_errors = 0;  // beats whose sof/eol disagree with the configured frame size
};

/// Census word of the window centre.  `win[j][i]` is the pixel (xo - Rx + i, yo - Ry + j);
/// `rin[j]` / `cin[i]` say whether its row / column lies inside the image.
template <class Cfg>
inline uint64_t census_word(const uint_t<8> (&win)[Cfg::CensusH][Cfg::CensusW], const bool (&rin)[Cfg::CensusH],
                            const bool (&cin)[Cfg::CensusW]) {
  constexpr int Rx = (Cfg::CensusW - 1) / 2, Ry = (Cfg::CensusH - 1) / 2;
  uint64_t word = 0;
  const int centre = win[Ry][Rx];
census_bits:
  for (int k = 0; k < Cfg::CensusBits; ++k) {
    CSGM_PRAGMA(HLS UNROLL)
    const int dx = Cfg::census_dx(k), dy = Cfg::census_dy(k);
    const int qi = Rx + dx, qj = Ry + dy;
    int bit = 0;
    if (Cfg::Pattern == params::CensusPattern::CenterSymmetric) {
      const int mi = Rx - dx, mj = Ry - dy;
      if (rin[qj] && cin[qi] && rin[mj] && cin[mi]) bit = win[qj][qi] < win[mj][mi];
    } else {
      if (rin[qj] && cin[qi]) bit = win[qj][qi] < centre;
    }
    word |= static_cast<uint64_t>(bit) << k;
  }
  return word;
}

template <class Cfg>
void census(stream<PixelBeat>& in, stream<CensusTok>& out, const Runtime& rt, CensusState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.left complete dim = 1)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.right complete dim = 1)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.lwin complete dim = 0)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.rwin complete dim = 0)
  constexpr int Rx = (Cfg::CensusW - 1) / 2, Ry = (Cfg::CensusH - 1) / 2, Rows = Cfg::CensusH,
                Cols = Cfg::CensusW;
  const int w = rt.width, h = rt.height;
  st.framing_errors = 0;
  int wslot = 0;  // line-buffer row that row y is written to (y mod Rows, by a counter)
census_row_loop:
  for (int y = 0; y < h + Ry; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight + Ry)
    // window row j is image row y - 2Ry + j, stored in line-buffer row (wslot + 1 + j) mod Rows
    // (Rows = 2Ry + 1); inside the image or not
    int slot[Rows];
    bool rin[Rows];
  census_rows:
    for (int j = 0; j < Rows; ++j) {
      CSGM_PRAGMA(HLS UNROLL)
      const int sj = wslot + 1 + j;
      slot[j] = sj >= Rows ? sj - Rows : sj;
      const int yy = y - 2 * Ry + j;
      rin[j] = yy >= 0 && yy < h;
    }
  census_col_loop:
    for (int x = 0; x < w + Rx; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth + Rx)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      // line-buffer row wslot is written, the others are read, each at column x: one access per
      // memory per pixel; a row is read again only one image row later
      CSGM_PRAGMA(HLS DEPENDENCE variable = st.left inter false)
      CSGM_PRAGMA(HLS DEPENDENCE variable = st.right inter false)
      // the new window column x: rows y - 2Ry .. y - 1 from the line buffers, row y from the input
      const bool col_in = x < w;
      uint_t<8> lcol[Rows], rcol[Rows];
    census_new_column:
      for (int j = 0; j < Rows - 1; ++j) {
        CSGM_PRAGMA(HLS UNROLL)
        lcol[j] = col_in ? st.left[slot[j]][x] : static_cast<uint_t<8>>(0);
        rcol[j] = col_in ? st.right[slot[j]][x] : static_cast<uint_t<8>>(0);
      }
      lcol[Rows - 1] = 0;
      rcol[Rows - 1] = 0;
      if (y < h && col_in) {
        const PixelBeat b = in.read();
        if (b.sof != (x == 0 && y == 0) || b.eol != (x == w - 1)) ++st.framing_errors;
        st.left[wslot][x] = b.left;
        st.right[wslot][x] = b.right;
        lcol[Rows - 1] = b.left;
        rcol[Rows - 1] = b.right;
      }
    census_shift:
      for (int j = 0; j < Rows; ++j) {
        CSGM_PRAGMA(HLS UNROLL)
        for (int i = 0; i + 1 < Cols; ++i) {
          CSGM_PRAGMA(HLS UNROLL)
          st.lwin[j][i] = st.lwin[j][i + 1];
          st.rwin[j][i] = st.rwin[j][i + 1];
        }
        st.lwin[j][Cols - 1] = lcol[j];
        st.rwin[j][Cols - 1] = rcol[j];
      }
      // output pixel (xo, yo) = (x - Rx, y - Ry): window column i is image column x - 2Rx + i
      const int xo = x - Rx, yo = y - Ry;
      if (xo >= 0 && yo >= 0) {
        bool cin[Cols];
      census_cols:
        for (int i = 0; i < Cols; ++i) {
          CSGM_PRAGMA(HLS UNROLL)
          const int xx = x - 2 * Rx + i;
          cin[i] = xx >= 0 && xx < w;
        }
        CensusTok t;
        t.cl = census_word<Cfg>(st.lwin, rin, cin);
        t.cr = census_word<Cfg>(st.rwin, rin, cin);
        t.grey = st.lwin[Ry][Rx];
        out.write(t);
      }
    }
    wslot = wslot + 1 == Rows ? 0 : wslot + 1;
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
