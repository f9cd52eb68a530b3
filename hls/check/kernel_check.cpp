// The CSGM_KERNEL_CHECK translation unit: every stage header and the HLS top, after the poison of
// kernel_check_prelude.hpp, compiled with -fno-exceptions -fno-rtti -Werror=vla
// -Werror=infinite-recursion, and instantiated for configurations that reach every code path
// (census and SAD cost, 8 and 4 paths, the interleaved and the sequential aggregate schedule,
// dense / centre-symmetric / checker census).  A forbidden construct in a kernel breaks the build.
#include "kernel_check_prelude.hpp"

#include "csgm/aggregate.hpp"
#include "csgm/census.hpp"
#include "csgm/cost.hpp"
#include "csgm/cost_sad.hpp"
#include "csgm/fill.hpp"
#include "csgm/lr_check.hpp"
#include "csgm/median.hpp"
#include "csgm/reorder.hpp"
#include "csgm/sgm_path.hpp"
#include "csgm/wta.hpp"
#include "csgm_top.hpp"

namespace csgm {
inline namespace CSGM_TYPE_NS {
namespace hls_top {
#define CSGM_KERNEL_CHECK_TOP(C) \
  template void top<params::C>(stream<AxisPair>&, stream<AxisDisp>&, stream<AxisAux>&, const Runtime&, bool);
CSGM_KERNEL_CHECK_TOP(Small)
CSGM_KERNEL_CHECK_TOP(Default)
CSGM_KERNEL_CHECK_TOP(TP4)
CSGM_KERNEL_CHECK_TOP(TOvl)
CSGM_KERNEL_CHECK_TOP(TCs)
CSGM_KERNEL_CHECK_TOP(TChk)
CSGM_KERNEL_CHECK_TOP(Sad5x5)
#undef CSGM_KERNEL_CHECK_TOP
}  // namespace hls_top
}  // namespace CSGM_TYPE_NS
}  // namespace csgm
