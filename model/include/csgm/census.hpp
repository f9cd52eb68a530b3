// Stage `census`: census transform of the left and right grey images (docs/fixed_point.md s2).
// Streaming: one PixelBeat in, one CensusTok out, raster order; the output of pixel (x, y) leaves
// once (x + rx, y + ry) has arrived (rows past the bottom and columns past the right edge are
// flushed by the same loop without input).
#pragma once

#include "csgm/runtime.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct CensusState {
  static constexpr int Rows = Cfg::CensusH;  // circular window of rows, the newest included
  uint_t<8> left[Rows][Cfg::MaxWidth];
  uint_t<8> right[Rows][Cfg::MaxWidth];
  int framing_errors = 0;  // beats whose sof/eol disagree with the configured frame size
};

/// Census word of the pixel (x, y).  `rows[j]` is the stored row y - Ry + j (or nullptr outside
/// the image); `interior` says every window pixel is inside the image (no border checks needed).
template <class Cfg>
inline uint64_t census_word(const uint_t<8>* const* rows, int x, int w, bool interior) {
  constexpr int Ry = (Cfg::CensusH - 1) / 2;
  uint64_t word = 0;
  const int centre = rows[Ry][x];
census_bits:
  for (int k = 0; k < Cfg::CensusBits; ++k) {
    CSGM_PRAGMA(HLS UNROLL)
    const int dx = Cfg::census_dx(k), dy = Cfg::census_dy(k);
    const uint_t<8>* rq = rows[Ry + dy];
    const int qx = x + dx;
    int bit = 0;
    if (Cfg::Pattern == params::CensusPattern::CenterSymmetric) {
      const uint_t<8>* rm = rows[Ry - dy];
      const int mx = x - dx;
      if (interior || (rq && rm && qx >= 0 && qx < w && mx >= 0 && mx < w)) bit = rq[qx] < rm[mx];
    } else {
      if (interior || (rq && qx >= 0 && qx < w)) bit = rq[qx] < centre;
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
  constexpr int Rx = (Cfg::CensusW - 1) / 2, Ry = (Cfg::CensusH - 1) / 2, Rows = Cfg::CensusH;
  const int w = rt.width, h = rt.height;
  st.framing_errors = 0;
census_row_loop:
  for (int y = 0; y < h + Ry; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight + Ry)
    // window rows of the output row y - Ry: stored rows y - 2Ry .. y, nullptr outside the image
    const uint_t<8>* lrows[Rows];
    const uint_t<8>* rrows[Rows];
    for (int j = 0; j < Rows; ++j) {
      const int yy = y - 2 * Ry + j;
      const bool in = yy >= 0 && yy < h;
      lrows[j] = in ? st.left[yy % Rows] : nullptr;
      rrows[j] = in ? st.right[yy % Rows] : nullptr;
    }
  census_col_loop:
    for (int x = 0; x < w + Rx; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth + Rx)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      if (y < h && x < w) {
        const PixelBeat b = in.read();
        if (b.sof != (x == 0 && y == 0) || b.eol != (x == w - 1)) ++st.framing_errors;
        st.left[y % Rows][x] = b.left;
        st.right[y % Rows][x] = b.right;
      }
      const int xo = x - Rx, yo = y - Ry;
      if (xo >= 0 && yo >= 0) {
        const bool interior = xo >= Rx && xo + Rx < w && yo >= Ry && yo + Ry < h;
        CensusTok t;
        t.cl = census_word<Cfg>(lrows, xo, w, interior);
        t.cr = census_word<Cfg>(rrows, xo, w, interior);
        t.grey = st.left[yo % Rows][xo];
        out.write(t);
      }
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
