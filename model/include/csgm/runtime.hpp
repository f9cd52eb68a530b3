// Runtime (per-frame) parameters, the run-time view of the generated configurations, and the
// validation every entry point uses.  Host code, not kernel code: the kernels include
// runtime_kernel.hpp (csgm::Runtime only) and take a validated Runtime.
#pragma once

#include <string>
#include <vector>

#include "csgm/runtime_kernel.hpp"
#include "csgm_params.hpp"

namespace csgm {

struct IntRange {
  int lo = 0;
  int hi = 0;
};

/// A generated configuration seen at run time (for the command line, validation and reports).
/// Its fields come from the key table of scripts/params/gen_params.py (KEYS, column host).
struct ConfigInfo {
#define CSGM_CI_STR(f, N) std::string f;
#define CSGM_CI_INT(f, N) int f = 0;
#define CSGM_CI_BOOL(f, N) bool f = false;
#define CSGM_CI_RANGE(k) IntRange r_##k;
#define CSGM_CI_NONE(k)
#define CSGM_CI_UNSUPPORTED(e, E) std::string e##_unsupported;
  CSGM_CONFIG_INFO_STRS(CSGM_CI_STR)
  CSGM_CONFIG_INFO_INTS(CSGM_CI_INT)
  CSGM_CONFIG_INFO_BOOLS(CSGM_CI_BOOL)
  /// range of every integer runtime key: r_width, r_height, r_num_disp, r_p1, r_p2, r_uniqueness, r_lr_tol
  CSGM_FOR_EACH_RUNTIME_KEY(CSGM_CI_RANGE, CSGM_CI_NONE)
  Runtime defaults;  // width/height 0: they come from the images
  /// engine support (ENGINE_LIMITS of gen_params.py): "" when the engine implements this
  /// configuration, else what it lacks: model_unsupported, hls_unsupported, rtl_unsupported
  CSGM_FOR_EACH_ENGINE(CSGM_CI_UNSUPPORTED)
#undef CSGM_CI_STR
#undef CSGM_CI_INT
#undef CSGM_CI_BOOL
#undef CSGM_CI_RANGE
#undef CSGM_CI_UNSUPPORTED

  template <class Cfg>
  static ConfigInfo of() {
    ConfigInfo c;
#define CSGM_CI_SET(f, N) c.f = Cfg::N;
#define CSGM_CI_SET_RANGE(k) c.r_##k = {Cfg::Range_##k.lo, Cfg::Range_##k.hi};
#define CSGM_CI_SET_DEFAULT(k) c.defaults.k = Cfg::Defaults::k;
#define CSGM_CI_SET_UNSUPPORTED(e, E) c.e##_unsupported = Cfg::E##Unsupported;
    CSGM_CONFIG_INFO_STRS(CSGM_CI_SET)
    CSGM_CONFIG_INFO_INTS(CSGM_CI_SET)
    CSGM_CONFIG_INFO_BOOLS(CSGM_CI_SET)
    CSGM_FOR_EACH_RUNTIME_KEY(CSGM_CI_SET_RANGE, CSGM_CI_NONE)
    CSGM_FOR_EACH_RUNTIME_DEFAULT(CSGM_CI_SET_DEFAULT, CSGM_CI_SET_DEFAULT)
    CSGM_FOR_EACH_ENGINE(CSGM_CI_SET_UNSUPPORTED)
#undef CSGM_CI_SET
#undef CSGM_CI_SET_RANGE
#undef CSGM_CI_SET_DEFAULT
#undef CSGM_CI_SET_UNSUPPORTED
#undef CSGM_CI_NONE
    return c;
  }

  /// "" when engine `kind` ("model", "hls", "rtl") implements this configuration, else what it
  /// lacks; an unknown kind has no limits here.
  const std::string& unsupported(const std::string& kind) const {
    static const std::string none;
#define CSGM_CI_GET_UNSUPPORTED(e, E) \
  if (kind == #e) return e##_unsupported;
    CSGM_FOR_EACH_ENGINE(CSGM_CI_GET_UNSUPPORTED)
#undef CSGM_CI_GET_UNSUPPORTED
    return none;
  }
};

/// One runtime key of the key table: an integer with its range, or a switch.
struct RuntimeKey {
  const char* name;
  int Runtime::*int_field;      // nullptr for a switch
  IntRange ConfigInfo::*range;  // nullptr for a switch
  bool Runtime::*bool_field;    // nullptr for an integer
};

/// Every runtime key (generated CSGM_FOR_EACH_RUNTIME_KEY), in the order reports list them.
inline const std::vector<RuntimeKey>& runtime_key_table() {
  static const std::vector<RuntimeKey> t = {
#define CSGM_RK_INT(k) {#k, &Runtime::k, &ConfigInfo::r_##k, nullptr},
#define CSGM_RK_BOOL(k) {#k, nullptr, nullptr, &Runtime::k},
      CSGM_FOR_EACH_RUNTIME_KEY(CSGM_RK_INT, CSGM_RK_BOOL)
#undef CSGM_RK_INT
#undef CSGM_RK_BOOL
  };
  return t;
}

/// nullptr if `name` is not a runtime key.
inline const RuntimeKey* find_runtime_key(const std::string& name) {
  for (const auto& k : runtime_key_table())
    if (name == k.name) return &k;
  return nullptr;
}

/// Every configuration of scripts/params/csgm_params.toml, in file order.
const std::vector<ConfigInfo>& all_configs();
/// nullptr if there is no such configuration.
const ConfigInfo* find_config(const std::string& name);
/// "small, default, d128"
std::string config_names();

/// The runtime keys, in the order reports list them.
const std::vector<std::string>& runtime_keys();

/// Check every runtime value against the configuration.  Returns "" when valid, else one line per
/// problem, each naming the key, its value and the allowed range.
std::string validate(const ConfigInfo& cfg, const Runtime& rt);

/// Apply "key=value" (from --set or a config file).  Returns "" or a message naming the key and
/// the allowed values.  Unknown keys, malformed numbers and out-of-range values are rejected.
std::string set_value(const ConfigInfo& cfg, Runtime& rt, const std::string& key, const std::string& value);

/// Value of a runtime key as text ("true"/"false" for switches).
std::string get_value(const Runtime& rt, const std::string& key);

/// On-chip buffer memory a configuration needs, in bits, computed from its parameters for a frame
/// width w (0 = max_width) and disparity count nd (0 = max_disp).  See docs/architecture.md.
struct MemoryBits {
  long long census_lines = 0;    // census line buffers, left + right grey
  long long path_lines = 0;      // path line buffers of the vertical/diagonal paths, both passes
  long long stripe_buffer = 0;   // forward sums, grey, census words (SAD: C) per pixel, StripeBufRows rows
  long long reorder = 0;         // disparity reorder buffer (one stripe: index word and confidence)
  long long post = 0;            // fill and median line buffers
  long long p2_table = 0;        // adaptive P2 per grey difference
  long long wta_beats = 0;       // lane folding: the folded WTA's beats of one pixel (0 unfolded)
  long long total() const { return census_lines + path_lines + stripe_buffer + reorder + post + p2_table + wta_beats; }
  long long whole_frame_cost_volume = 0;  // what full-frame SGM of the same size stores instead
};
MemoryBits memory_bits(const ConfigInfo& cfg, int w = 0, int nd = 0, int h = 0);

}  // namespace csgm
