// census-sgm's AXI4-Stream side-channel types, for builds against the open-source ap_int headers
// (../shared/third_party/hls_ap_types), which do not include Vitis HLS' ap_axi_sdata.h.  Put on the
// include path only when the vendor's own header is absent (hls/CMakeLists.txt); written from the
// documented interface: ap_axiu<D, U, TI, TD> (unsigned TDATA) and ap_axis<D, U, TI, TD> (signed)
// with the fields data, keep, strb, user, last, id, dest.  A side channel of width 0 (no TUSER,
// TID or TDEST on the port) is held in a 1-bit field that stays 0, so code that never touches it
// compiles against either header.
#ifndef CSGM_COMPAT_AP_AXI_SDATA_H
#define CSGM_COMPAT_AP_AXI_SDATA_H

#include <ap_int.h>

namespace csgm_compat_axi {
template <int W>
struct FieldW {
  static const int value = W > 0 ? W : 1;
};
}  // namespace csgm_compat_axi

template <int D, int U, int TI, int TD>
struct ap_axiu {
  ap_uint<D> data;
  ap_uint<(D + 7) / 8> keep;
  ap_uint<(D + 7) / 8> strb;
  ap_uint<csgm_compat_axi::FieldW<U>::value> user;
  ap_uint<1> last;
  ap_uint<csgm_compat_axi::FieldW<TI>::value> id;
  ap_uint<csgm_compat_axi::FieldW<TD>::value> dest;
  ap_axiu() : data(0), keep(0), strb(0), user(0), last(0), id(0), dest(0) {}
};

template <int D, int U, int TI, int TD>
struct ap_axis {
  ap_int<D> data;
  ap_uint<(D + 7) / 8> keep;
  ap_uint<(D + 7) / 8> strb;
  ap_uint<csgm_compat_axi::FieldW<U>::value> user;
  ap_uint<1> last;
  ap_uint<csgm_compat_axi::FieldW<TI>::value> id;
  ap_uint<csgm_compat_axi::FieldW<TD>::value> dest;
  ap_axis() : data(0), keep(0), strb(0), user(0), last(0), id(0), dest(0) {}
};

#endif  // CSGM_COMPAT_AP_AXI_SDATA_H
