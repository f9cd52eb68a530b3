// Tokens passed between the model stages.  Each stream carries one token per pixel; the RTL passes
// the same fields between the modules of the same names (docs/architecture.md).
#pragma once

#include "csgm/hw_types.hpp"
#include "csgm_params.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {

/// A token field the configuration gives the width of: exactly W bits under HLS (ap_uint<W>), and
/// under g++ the NativeW-bit integer the model has always stored it in (the same layout, the same
/// speed; uint_t<W> alone would shrink some fields to uint8_t).  W <= NativeW is checked where a
/// token uses it.
template <int W, int NativeW>
using field_t = uint_t<(CSGM_HLS ? W : NativeW)>;

/// The disparity word of every stage after the WTA (docs/fixed_point.md s11; rtl/csgm_pkg.sv
/// DispWordW, the same in every configuration).
using disp_word_t = uint_t<params::DispWordBits>;

/// One input beat: the left and right grey pixel of the same position (AXI4-Stream video beat:
/// sof = tuser, eol = tlast).
struct PixelBeat {
  uint_t<8> left = 0;
  uint_t<8> right = 0;
  bool sof = false;
  bool eol = false;
};

/// census -> cost: census words of left and right image at (x, y), and the left grey value
/// (the adaptive P2 of the path units needs it).  64-bit words: the token is the same for every
/// configuration (CensusBits <= 64).
struct CensusTok {
  uint64_t cl = 0;
  uint64_t cr = 0;
  uint_t<8> grey = 0;
};

/// cost -> aggregate: C(x, y, d) for d < D (raster order), with the census words it came from
/// (the stripe buffer keeps those instead of C; 0 with the SAD cost).
template <class Cfg>
struct CostTok {
  static_assert(Cfg::CostW <= 8, "CostTok: a cost fits 8 bits (docs/fixed_point.md)");
  field_t<Cfg::CostW, 8> c[Cfg::MaxDisp];
  uint_t<8> grey;
  uint_t<Cfg::CensusBits> cl;
  uint_t<Cfg::CensusBits> cr;
};

/// aggregate -> wta: S(x, y, d) in backward-pass order (per stripe: rows bottom to top, each row
/// right to left), with the pixel position.
template <class Cfg>
struct AggTok {
  static_assert(Cfg::AggCostW <= 16 && Cfg::XW <= 16 && Cfg::YW <= 16, "AggTok: fields of at most 16 bits");
  field_t<Cfg::AggCostW, 16> s[Cfg::MaxDisp];
  field_t<Cfg::XW, 16> x;
  field_t<Cfg::YW, 16> y;
};

/// wta -> lr_check: the disparity word and integer winner, with S passed on for the right view.
template <class Cfg>
struct WtaTok {
  static_assert(Cfg::DispIdxW <= 16 && Cfg::AggCostW <= 16 && Cfg::XW <= 16 && Cfg::YW <= 16,
                "WtaTok: fields of at most 16 bits");
  disp_word_t word;                // 16*d* + delta, or DispInvalid
  field_t<Cfg::DispIdxW, 16> dint;  // integer winner d* < MaxDisp (also when the word is invalid)
  uint_t<16> conf;                 // confidence, see docs/fixed_point.md (wta)
  field_t<Cfg::AggCostW, 16> s[Cfg::MaxDisp];
  field_t<Cfg::XW, 16> x;
  field_t<Cfg::YW, 16> y;
};

/// lr_check -> reorder (backward-pass order) and reorder -> median -> fill (raster order).
struct DispTok {
  disp_word_t word = 0;
  uint_t<16> conf = 0;
  uint_t<16> x = 0;
  uint_t<16> y = 0;
};

/// Output beat: the final disparity word (sof = tuser, eol = tlast).
struct OutBeat {
  disp_word_t disp = 0;
  bool sof = false;
  bool eol = false;
};

/// The invalid marker of the disparity word (generated: csgm_params.hpp).
constexpr int kDispInvalid = params::DispInvalidWord;

}  // namespace CSGM_TYPE_NS
}  // namespace csgm
