// Stage `reorder`: back from backward-pass order (per stripe: rows bottom to top, right to left) to
// raster order.  One stripe of disparity words; the RTL uses a single buffer whose address order
// reverses every stripe.
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct ReorderState {
  // two banks: stripe k is taken in (backward order) into bank k & 1 while stripe k - 1 leaves in
  // raster order from the other
  uint_t<16> word[2][Cfg::StripeRows * Cfg::MaxWidth];
  uint_t<16> conf[2][Cfg::StripeRows * Cfg::MaxWidth];
};

template <class Cfg>
void reorder(stream<DispTok>& in, stream<DispTok>& out, const Runtime& rt, ReorderState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  constexpr int S = Cfg::StripeRows;
  const int w = rt.width, h = rt.height;
  const int ns = (h + S - 1) / S;
  int kin = 0, kout = 0;  // stripe being taken in / emitted
  long iin = 0, iout = 0;  // pixel counters inside them
  int xout = 0, yout = 0;  // position of the pixel emitted next (counters, no / or %)
  auto stripe_px = [&](int k) { return static_cast<long>(imin(S, h - k * S)) * w; };
reorder_slot_loop:
  for (long t = 0; kout < ns; ++t) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 64 max = (Cfg::MaxHeight + Cfg::StripeRows) * Cfg::MaxWidth)
    CSGM_PRAGMA(HLS PIPELINE II = 1)
    // no DEPENDENCE ... inter false on the two banks: at the bank switch the entry written last is
    // read one slot later (a true dependence at distance 1, docs/hls.md "II per stage")
    // emit one raster pixel of a complete stripe
    if (kout < kin) {
      const int b = kout & 1;
      DispTok o;
      o.word = st.word[b][iout];
      o.conf = st.conf[b][iout];
      o.x = fit<16>(xout);
      o.y = fit<16>(yout);
      out.write(o);
      if (++xout == w) {
        xout = 0;
        ++yout;
      }
      if (++iout == stripe_px(kout)) {
        iout = 0;
        ++kout;
      }
    }
    // take one token in while its bank is free (stripe kin - 2 has left)
    if (kin < ns && kin <= kout + 1) {
      const DispTok tk = in.read();
      const int b = kin & 1;
      const long a = static_cast<long>(tk.y - kin * S) * w + tk.x;
      st.word[b][a] = tk.word;
      st.conf[b][a] = tk.conf;
      if (++iin == stripe_px(kin)) {
        iin = 0;
        ++kin;
      }
    }
  }
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
