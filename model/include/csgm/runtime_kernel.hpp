// The per-frame parameters a kernel takes (csgm::Runtime): the one part of runtime.hpp the stage
// functions and the HLS top need.  Kernel code (hls/check compiles it after the poison of
// kernel_check_prelude.hpp): no strings, no containers.  The host view of a configuration, the
// validation and the key=value parsing are in runtime.hpp.
#pragma once

#include "csgm_params.hpp"

namespace csgm {

/// Per-frame values, validated before a kernel sees them.  One field per runtime key of the key
/// table (scripts/params/gen_params.py, RUNTIME_KEYS; docs/parameters.md), in report order:
/// width, height, num_disp, p1, p2 (int), p2_adaptive (bool), uniqueness (int), lr_check (bool),
/// lr_tol (int), subpixel, median, fill (bool).  Defaults come from the configuration
/// ([config.NAME.defaults]); width and height from the images.
struct Runtime {
#define CSGM_RUNTIME_INT_FIELD(k) int k = 0;
#define CSGM_RUNTIME_BOOL_FIELD(k) bool k = false;
  CSGM_FOR_EACH_RUNTIME_KEY(CSGM_RUNTIME_INT_FIELD, CSGM_RUNTIME_BOOL_FIELD)
#undef CSGM_RUNTIME_INT_FIELD
#undef CSGM_RUNTIME_BOOL_FIELD
};

}  // namespace csgm
