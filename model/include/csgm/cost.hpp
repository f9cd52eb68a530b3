// Stage `cost`: Hamming matching cost for all disparities (docs/fixed_point.md s3).
// The right census words of the current row sit in a shift register of MaxDisp slots; at the first
// pixel of a row every slot is loaded with cR(0, y), which is the left-border clamp
// C(x, y, d) = popcount(cL(x, y) ^ cR(max(x - d, 0), y)).
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct CostState {
  using Word = uint_t<Cfg::CensusBits>;
  Word right_sr[Cfg::MaxDisp];
};

/// One pixel of the cost stage: shift the right census word in and compute the D costs.
template <class Cfg>
inline void cost_pixel(const CensusTok& t, bool row_start, int nd, CostState<Cfg>& st, CostTok<Cfg>& o) {
  using Word = typename CostState<Cfg>::Word;
  const Word cr = static_cast<Word>(t.cr), cl = static_cast<Word>(t.cl);
  // shift register: slot d takes slot d-1, slot 0 the new word; at a row start every slot takes it
  // (the left-border clamp)
cost_shift:
  for (int d = Cfg::MaxDisp - 1; d >= 1; --d) {
    CSGM_PRAGMA(HLS UNROLL)
    st.right_sr[d] = row_start ? cr : st.right_sr[d - 1];
  }
  st.right_sr[0] = cr;
  // every lane (constant bounds), lanes d >= nd masked to 0
cost_lanes:
  for (int d = 0; d < Cfg::MaxDisp; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    const int c = popcount<Cfg::CensusBits>(cl ^ st.right_sr[d]);
    o.c[d] = static_cast<uint_t<8>>(d < nd ? c : 0);
  }
  o.grey = t.grey;
  o.cl = cl;
  o.cr = cr;
}

template <class Cfg>
void cost(stream<CensusTok>& in, stream<CostTok<Cfg>>& out, const Runtime& rt, CostState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  CSGM_PRAGMA(HLS ARRAY_PARTITION variable = st.right_sr complete)
cost_row_loop:
  for (int y = 0; y < rt.height; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight)
  cost_col_loop:
    for (int x = 0; x < rt.width; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth)
      CSGM_PRAGMA(HLS PIPELINE II = 1)
      CostTok<Cfg> o;
      cost_pixel<Cfg>(in.read(), x == 0, rt.num_disp, st, o);
      out.write(o);
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
