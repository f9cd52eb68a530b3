// Stage `aggregate`: the forward path units, the stripe buffer, the backward path units and the sum
// over paths (docs/fixed_point.md s4-s6).
//
// Forward pass, raster order: LR, TL, T, TR run across the whole frame; their sum F, the cost C and
// the grey value go into the stripe buffer.  The backward pass of stripe k runs over rows E_k-1
// down to k*S (E_k = min((k+1)*S + O, H)), each right to left: RL, BR, B, BL restart at row E_k-1,
// and S = F + sum of the backward paths leaves for the stripe's own rows.
//
// Two schedules give the same values:
// - stripe_overlap = 0 (the hardware schedule): one loop over time slots.  In each slot the
//   backward unit processes one pixel of stripe k while the forward units process one pixel of
//   stripe k+1.  A single buffer of StripeRows*W entries serves both: stripe k is stored in raster
//   order at addresses i or N-1-i, alternating with k, so the backward read of a slot and the forward
//   write of the same slot hit the same address (read before write).  A short last stripe and the
//   drain after the frame's last pixel are slots without input.
// - stripe_overlap > 0: the backward pass covers S+O rows per S new rows, so the input would have to
//   wait; the C-simulation schedule runs each backward pass once its last row is in, over a ring of
//   S+O rows (the RTL stalls the input for the O extra rows, docs/rtl.md).
#pragma once

#include "csgm/runtime_kernel.hpp"
#include "csgm/sgm_path.hpp"
#include "csgm/types.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

template <class Cfg>
struct AggregateState {
  static constexpr int W = Cfg::MaxWidth;
  static constexpr int D = Cfg::MaxDisp;
  static constexpr int Entries = Cfg::StripeBufRows * Cfg::MaxWidth;
  // stripe buffer: C, F and the grey value of every pixel of the backward pass
  uint_t<8> sb_cost[Entries][D];
  uint_t<16> sb_fwd[Entries][D];
  uint_t<8> sb_grey[Entries];
  // previous / current row of the vertical and diagonal paths (index: row parity)
  // (each entry also holds the grey value of its pixel, PathVec::grey)
  PathVec<Cfg> fwd_row[3][2][W];  // TL, T, TR
  PathVec<Cfg> bwd_row[3][2][W];  // BR, B, BL
  PathVec<Cfg> fwd_h[2];          // LR, ping-pong between pixels
  PathVec<Cfg> bwd_h[2];          // RL, ping-pong between pixels
  int fwd_hi = 0, bwd_hi = 0;
  int fwd_gleft = 0, bwd_gright = 0;
  P2Table p2;
};

namespace detail {

template <class Cfg>
inline int stripe_end(int k, int h) {
  const long e = static_cast<long>(k + 1) * Cfg::StripeRows + Cfg::StripeOverlap;
  return e < h ? static_cast<int>(e) : h;
}

/// Forward units for pixel (x, y); writes C, F and the grey value to buffer entry `a`.
template <class Cfg>
inline void fwd_pixel(const CostTok<Cfg>& t, int x, int y, int a, const Runtime& rt, AggregateState<Cfg>& st) {
  constexpr bool P8 = Cfg::NumPaths == 8;
  const int w = rt.width, nd = rt.num_disp, p1 = rt.p1;
  const int cur = y & 1, prv = cur ^ 1;
  const int g = t.grey;
  // LR from (x-1, y)
  {
    const bool v = x >= 1;
    const int p2e = v ? st.p2.at(iabs(g - st.fwd_gleft)) : 0;
    sgm_path<Cfg>(t.c, st.fwd_h[st.fwd_hi], v, p1, p2e, nd, st.fwd_h[st.fwd_hi ^ 1]);
    st.fwd_hi ^= 1;
  }
  const PathVec<Cfg>& llr = st.fwd_h[st.fwd_hi];
  if (P8) {
    // TL from (x-1, y-1)
    const bool vtl = y >= 1 && x >= 1;
    const PathVec<Cfg>& qtl = st.fwd_row[0][prv][vtl ? x - 1 : x];
    const int p2tl = vtl ? st.p2.at(iabs(g - static_cast<int>(qtl.grey))) : 0;
    sgm_path<Cfg>(t.c, qtl, vtl, p1, p2tl, nd, st.fwd_row[0][cur][x]);
    st.fwd_row[0][cur][x].grey = t.grey;
    // TR from (x+1, y-1)
    const bool vtr = y >= 1 && x <= w - 2;
    const PathVec<Cfg>& qtr = st.fwd_row[2][prv][vtr ? x + 1 : x];
    const int p2tr = vtr ? st.p2.at(iabs(g - static_cast<int>(qtr.grey))) : 0;
    sgm_path<Cfg>(t.c, qtr, vtr, p1, p2tr, nd, st.fwd_row[2][cur][x]);
    st.fwd_row[2][cur][x].grey = t.grey;
  }
  // T from (x, y-1)
  const bool vt = y >= 1;
  const PathVec<Cfg>& qt = st.fwd_row[1][prv][x];
  const int p2t = vt ? st.p2.at(iabs(g - static_cast<int>(qt.grey))) : 0;
  sgm_path<Cfg>(t.c, qt, vt, p1, p2t, nd, st.fwd_row[1][cur][x]);
  st.fwd_row[1][cur][x].grey = t.grey;
  // forward sum into the stripe buffer
  uint_t<16>* f = st.sb_fwd[a];
  const int16_t* lr = llr.l + 1;
  const int16_t* tt = st.fwd_row[1][cur][x].l + 1;
  if (P8) {
    const int16_t* tl = st.fwd_row[0][cur][x].l + 1;
    const int16_t* tr = st.fwd_row[2][cur][x].l + 1;
  fsum8_lanes:
    for (int d = 0; d < Cfg::MaxDisp; ++d) {
      CSGM_PRAGMA(HLS UNROLL)
      f[d] = fit<Cfg::FwdCostW>(d < nd ? lr[d] + tt[d] + tl[d] + tr[d] : 0);
    }
  } else {
  fsum2_lanes:
    for (int d = 0; d < Cfg::MaxDisp; ++d) {
      CSGM_PRAGMA(HLS UNROLL)
      f[d] = fit<Cfg::FwdCostW>(d < nd ? lr[d] + tt[d] : 0);
    }
  }
copy_cost_lanes:
  for (int d = 0; d < Cfg::MaxDisp; ++d) {
    CSGM_PRAGMA(HLS UNROLL)
    st.sb_cost[a][d] = t.c[d];
  }
  st.sb_grey[a] = t.grey;
  st.fwd_gleft = g;
}

/// Backward units for pixel (x, y) of a pass whose last row is e-1, from buffer entry `a`; emits
/// S when `emit`.
template <class Cfg>
inline void bwd_pixel(int x, int y, int e, int a, bool emit, stream<AggTok<Cfg>>& out, const Runtime& rt,
                      AggregateState<Cfg>& st) {
  constexpr bool P8 = Cfg::NumPaths == 8;
  const int w = rt.width, nd = rt.num_disp, p1 = rt.p1;
  const int cur = y & 1, prv = cur ^ 1;
  const bool below = y + 1 < e;  // the row below belongs to this pass
  const uint_t<8>* c = st.sb_cost[a];
  const int g = st.sb_grey[a];
  // RL from (x+1, y)
  {
    const bool v = x <= w - 2;
    const int p2e = v ? st.p2.at(iabs(g - st.bwd_gright)) : 0;
    sgm_path<Cfg>(c, st.bwd_h[st.bwd_hi], v, p1, p2e, nd, st.bwd_h[st.bwd_hi ^ 1]);
    st.bwd_hi ^= 1;
  }
  const PathVec<Cfg>& lrl = st.bwd_h[st.bwd_hi];
  if (P8) {
    // BR from (x+1, y+1)
    const bool vbr = below && x <= w - 2;
    const PathVec<Cfg>& qbr = st.bwd_row[0][prv][vbr ? x + 1 : x];
    const int p2br = vbr ? st.p2.at(iabs(g - static_cast<int>(qbr.grey))) : 0;
    sgm_path<Cfg>(c, qbr, vbr, p1, p2br, nd, st.bwd_row[0][cur][x]);
    st.bwd_row[0][cur][x].grey = fit<8>(g);
    // BL from (x-1, y+1)
    const bool vbl = below && x >= 1;
    const PathVec<Cfg>& qbl = st.bwd_row[2][prv][vbl ? x - 1 : x];
    const int p2bl = vbl ? st.p2.at(iabs(g - static_cast<int>(qbl.grey))) : 0;
    sgm_path<Cfg>(c, qbl, vbl, p1, p2bl, nd, st.bwd_row[2][cur][x]);
    st.bwd_row[2][cur][x].grey = fit<8>(g);
  }
  // B from (x, y+1)
  const PathVec<Cfg>& qb = st.bwd_row[1][prv][x];
  const int p2b = below ? st.p2.at(iabs(g - static_cast<int>(qb.grey))) : 0;
  sgm_path<Cfg>(c, qb, below, p1, p2b, nd, st.bwd_row[1][cur][x]);
  st.bwd_row[1][cur][x].grey = fit<8>(g);
  st.bwd_gright = g;
  if (!emit) return;
  AggTok<Cfg> o;
  const uint_t<16>* f = st.sb_fwd[a];
  const int16_t* rl = lrl.l + 1;
  const int16_t* b = st.bwd_row[1][cur][x].l + 1;
  if (P8) {
    const int16_t* br = st.bwd_row[0][cur][x].l + 1;
    const int16_t* bl = st.bwd_row[2][cur][x].l + 1;
  sum8_lanes:
    for (int d = 0; d < Cfg::MaxDisp; ++d) {
      CSGM_PRAGMA(HLS UNROLL)
      o.s[d] = fit<Cfg::AggCostW>(d < nd ? static_cast<int>(f[d]) + rl[d] + b[d] + br[d] + bl[d] : 0);
    }
  } else {
  sum4_lanes:
    for (int d = 0; d < Cfg::MaxDisp; ++d) {
      CSGM_PRAGMA(HLS UNROLL)
      o.s[d] = fit<Cfg::AggCostW>(d < nd ? static_cast<int>(f[d]) + rl[d] + b[d] : 0);
    }
  }
  o.x = fit<16>(x);
  o.y = fit<16>(y);
  out.write(o);
}

/// stripe_overlap > 0: each backward pass runs once its last row is in, over a ring of S+O rows.
template <class Cfg>
void aggregate_sequential(stream<CostTok<Cfg>>& in, stream<AggTok<Cfg>>& out, const Runtime& rt,
                          AggregateState<Cfg>& st) {
  constexpr int R = Cfg::StripeBufRows, W = Cfg::MaxWidth;
  const int w = rt.width, h = rt.height;
  int k = 0;  // next stripe whose backward pass is due
seq_fwd_row_loop:
  for (int y = 0; y < h; ++y) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxHeight)
  seq_fwd_col_loop:
    for (int x = 0; x < w; ++x) {
      CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 8 max = Cfg::MaxWidth)
      fwd_pixel<Cfg>(in.read(), x, y, (y % R) * W + x, rt, st);
    }
  seq_stripe_loop:
    while (k * Cfg::StripeRows < h && y == stripe_end<Cfg>(k, h) - 1) {
      const int y0 = k * Cfg::StripeRows, e = stripe_end<Cfg>(k, h);
      const int own_end = imin(y0 + Cfg::StripeRows, h);
    seq_bwd_row_loop:
      for (int yb = e - 1; yb >= y0; --yb)
      seq_bwd_col_loop:
        for (int xb = w - 1; xb >= 0; --xb) bwd_pixel<Cfg>(xb, yb, e, (yb % R) * W + xb, yb < own_end, out, rt, st);
      ++k;
    }
  }
}

/// stripe_overlap = 0: the hardware schedule (one forward and one backward pixel per slot).
template <class Cfg>
void aggregate_interleaved(stream<CostTok<Cfg>>& in, stream<AggTok<Cfg>>& out, const Runtime& rt,
                           AggregateState<Cfg>& st) {
  constexpr int S = Cfg::StripeRows;
  const int w = rt.width, h = rt.height;
  const long n_in = static_cast<long>(w) * h;
  const int num_stripes = (h + S - 1) / S;
  const long full = static_cast<long>(S) * w;
  // forward position: pixel (xf, yf), stripe kf, index fi inside the stripe (raster order)
  int xf = 0, yf = 0, rf = 0, kf = 0;
  long fi = 0;
  // backward pass in progress: stripe kb (or -1), its pixel (xb, yb) and descending raster index bi
  int kb = -1, xb = 0, yb = 0;
  long bi = 0;
  int ready = 0;  // stripes whose input is complete (their backward pass may start)
  int done = 0;   // stripes whose backward pass is complete
  // at most one frame of input plus the last stripe's drain, plus waiting for a short last stripe
  const long max_slots = n_in + 2L * S * w;
  // (counters instead of / and %: every index below advances by one per slot)
agg_slot_loop:
  for (long t = 0; t < max_slots && done < num_stripes; ++t) {
    CSGM_PRAGMA(HLS LOOP_TRIPCOUNT min = 64 max = Cfg::MaxWidth * (Cfg::MaxHeight + 2 * Cfg::StripeRows))
    CSGM_PRAGMA(HLS PIPELINE II = 1)
    // The backward read and the forward write of a slot hit one stripe-buffer address (read
    // first).  No "inter false" on the stripe buffer: the first backward pixel of a stripe reads
    // the entry the forward unit wrote one slot earlier (a true dependence at distance 1, then 3,
    // 5, ...), which the tool must see.  The path line buffers are written in one row parity and
    // read in the other: an entry is read again at least w - 1 >= 4 slots after its write.
    CSGM_PRAGMA(HLS DEPENDENCE variable = st.fwd_row inter RAW distance = 4 true)
    CSGM_PRAGMA(HLS DEPENDENCE variable = st.bwd_row inter RAW distance = 4 true)
    // start the next backward pass once its stripe is complete and the unit is free
    if (kb < 0 && done < ready) {
      kb = done;
      const int rows = imin(S, h - kb * S);
      bi = static_cast<long>(rows) * w - 1;
      xb = w - 1;
      yb = kb * S + rows - 1;
    }
    // backward pixel first: it reads the entry the forward write of this slot overwrites
    if (kb >= 0) {
      const int a = static_cast<int>((kb & 1) ? full - 1 - bi : bi);
      bwd_pixel<Cfg>(xb, yb, stripe_end<Cfg>(kb, h), a, true, out, rt, st);
      if (bi == 0) {
        kb = -1;
        ++done;
      } else {
        --bi;
        if (xb == 0) {
          xb = w - 1;
          --yb;
        } else {
          --xb;
        }
      }
    }
    if (yf < h) {
      const int a = static_cast<int>((kf & 1) ? full - 1 - fi : fi);
      fwd_pixel<Cfg>(in.read(), xf, yf, a, rt, st);
      ++fi;
      if (++xf == w) {
        xf = 0;
        ++yf;
        if (++rf == S || yf == h) {
          rf = 0;
          ++kf;
          fi = 0;
          ++ready;
        }
      }
    }
  }
}

template <class Cfg>
inline void aggregate_schedule(stream<CostTok<Cfg>>& in, stream<AggTok<Cfg>>& out, const Runtime& rt,
                               AggregateState<Cfg>& st, Tag<true>) {
  aggregate_interleaved<Cfg>(in, out, rt, st);
}
template <class Cfg>
inline void aggregate_schedule(stream<CostTok<Cfg>>& in, stream<AggTok<Cfg>>& out, const Runtime& rt,
                               AggregateState<Cfg>& st, Tag<false>) {
  aggregate_sequential<Cfg>(in, out, rt, st);
}

}  // namespace detail

template <class Cfg>
void aggregate(stream<CostTok<Cfg>>& in, stream<AggTok<Cfg>>& out, const Runtime& rt, AggregateState<Cfg>& st) {
  CSGM_PRAGMA(HLS INLINE off)
  st.p2.build(rt.p1, rt.p2, rt.p2_adaptive);
  st.fwd_hi = st.bwd_hi = 0;
  st.fwd_gleft = st.bwd_gright = 0;
  // the schedule is chosen at compile time (tag dispatch: the kernels are C++14, no if constexpr)
  detail::aggregate_schedule<Cfg>(in, out, rt, st, Tag<Cfg::StripeOverlap == 0>());
}

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
