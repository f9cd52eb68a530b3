// Tokens passed between the model stages.  Each stream carries one token per pixel; the RTL passes
// the same fields between the modules of the same names (docs/architecture.md).
#pragma once

#include "csgm/hw_types.hpp"
#include "csgm_params.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

/// One input beat: the left and right grey pixel of the same position (AXI4-Stream video beat:
/// sof = tuser, eol = tlast).
struct PixelBeat {
  uint_t<8> left = 0;
  uint_t<8> right = 0;
  bool sof = false;
  bool eol = false;
};

/// census -> cost: census words of left and right image at (x, y), and the left grey value
/// (the adaptive P2 of the path units needs it).
struct CensusTok {
  uint64_t cl = 0;
  uint64_t cr = 0;
  uint_t<8> grey = 0;
};

/// cost -> aggregate: C(x, y, d) for d < D (raster order), with the census words it came from
/// (the stripe buffer keeps those instead of C; 0 with the SAD cost).
template <class Cfg>
struct CostTok {
  uint_t<8> c[Cfg::MaxDisp];
  uint_t<8> grey;
  uint_t<Cfg::CensusBits> cl;
  uint_t<Cfg::CensusBits> cr;
};

/// aggregate -> wta: S(x, y, d) in backward-pass order (per stripe: rows bottom to top, each row
/// right to left), with the pixel position.
template <class Cfg>
struct AggTok {
  uint_t<16> s[Cfg::MaxDisp];
  uint_t<16> x;
  uint_t<16> y;
};

/// wta -> lr_check: the disparity word and integer winner, with S passed on for the right view.
template <class Cfg>
struct WtaTok {
  uint_t<16> word;  // 16*d* + delta, or DispInvalid
  uint_t<16> dint;  // integer winner d* (also when the word is invalid)
  uint_t<16> conf;  // confidence, see docs/fixed_point.md (wta)
  uint_t<16> s[Cfg::MaxDisp];
  uint_t<16> x;
  uint_t<16> y;
};

/// lr_check -> reorder (backward-pass order) and reorder -> median -> fill (raster order).
struct DispTok {
  uint_t<16> word = 0;
  uint_t<16> conf = 0;
  uint_t<16> x = 0;
  uint_t<16> y = 0;
};

/// Output beat: the final disparity word (sof = tuser, eol = tlast).
struct OutBeat {
  uint_t<16> disp = 0;
  bool sof = false;
  bool eol = false;
};

/// The invalid marker of the disparity word (generated: csgm_params.hpp).
constexpr int kDispInvalid = params::DispInvalidWord;

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
