// Stage `fill`: per-row background fill of invalid pixels (docs/fixed_point.md s9).  Raster in;
// out: the filled words (to the median) and, unchanged, the unfilled words with their confidence.
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct FillState {
  // two banks: row y is taken in while row y - 1 is filled and emitted.  While a row comes in, the
  // invalid pixels are grouped into runs; a valid pixel closes the open run and is its right
  // neighbour, so the emit pass needs no right-to-left scan.
  uint_t<16> word[2][Cfg::MaxWidth];
  uint_t<16> conf[2][Cfg::MaxWidth];
  uint_t<16> run[2][Cfg::MaxWidth];      // run index of an invalid pixel
  uint_t<16> run_end[2][Cfg::MaxWidth];  // valid word that closes run r
  uint_t<16> runs_closed[2];             // runs closed in the row (the last open one has no right side)
  int open_run = 0;
};

template <class Cfg>
void fill(stream<DispTok>& in, stream<DispTok>& out, stream<DispTok>& unfilled, const Runtime& rt,
          FillState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  const int w = rt.width, h = rt.height;
  int row = 0, x = 0;
  int left = kDispInvalid;  // nearest valid word left of the emitted pixel
fill_slot_loop:
  for (long t = 0; t < static_cast<long>(h + 1) * w; ++t) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 64 max = (Cfg::MaxHeight + 1) * Cfg::MaxWidth)
    CSGM_PRAGMA(HLS PIPELINE II = 1)
    // no DEPENDENCE ... inter false on the two banks: at the bank switch the entry written last is
    // read one slot later (a true dependence at distance 1, docs/hls.md "II per stage")
    if (row >= 1) {
      const int b = (row - 1) & 1;
      if (x == 0) left = kDispInvalid;
      const int v = st.word[b][x];
      int o = v;
      if (v == kDispInvalid && rt.fill) {
        const int r = st.run[b][x];
        const int right = r < st.runs_closed[b] ? static_cast<int>(st.run_end[b][r]) : kDispInvalid;
        o = imin(left, right);  // the invalid marker is the largest word: min picks a valid one
      }
      if (v != kDispInvalid) left = v;
      DispTok f;
      f.word = fit<16>(o);
      f.conf = st.conf[b][x];
      f.x = fit<16>(x);
      f.y = fit<16>(row - 1);
      out.write(f);
      DispTok u = f;
      u.word = fit<16>(v);
      unfilled.write(u);
    }
    if (row < h) {
      const int b = row & 1;
      if (x == 0) st.open_run = 0;
      const DispTok tk = in.read();
      st.word[b][x] = tk.word;
      st.conf[b][x] = tk.conf;
      if (tk.word == kDispInvalid) {
        st.run[b][x] = fit<16>(st.open_run);
      } else {
        st.run_end[b][st.open_run] = tk.word;  // closes the run (possibly empty) left of x
        ++st.open_run;
      }
      if (x == w - 1) st.runs_closed[b] = fit<16>(st.open_run);
    }
    if (++x == w) {
      x = 0;
      ++row;
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
