// Runtime (per-frame) parameters, the run-time view of the generated configurations, and the
// validation every entry point uses.  Not kernel code: the kernels take a validated Runtime.
#pragma once

#include <string>
#include <vector>

#include "csgm_params.hpp"

namespace csgm {

/// Per-frame values.  Defaults come from the configuration ([config.NAME.defaults]).
struct Runtime {
  int width = 0;
  int height = 0;
  int num_disp = 0;
  int p1 = 0;
  int p2 = 0;
  bool p2_adaptive = false;
  int uniqueness = 0;
  bool lr_check = false;
  int lr_tol = 0;
  bool subpixel = false;
  bool median = false;
  bool fill = false;
};

struct IntRange {
  int lo = 0;
  int hi = 0;
};

/// A generated configuration seen at run time (for the command line, validation and reports).
struct ConfigInfo {
  std::string name;
  std::string description;
  int max_width = 0, max_height = 0, max_disp = 0, disp_step = 0;
  int census_w = 0, census_h = 0, census_bits = 0;
  std::string census_pattern, cost;
  int cost_max = 0, cost_bits = 0, num_paths = 0;
  bool full_frame_stripes = false;
  int stripe_rows = 0, stripe_overlap = 0, stripe_buf_rows = 0;
  int path_cost_bits = 0, p2_max = 0, fwd_cost_bits = 0, agg_cost_bits = 0;
  IntRange r_width, r_height, r_num_disp, r_p1, r_p2, r_uniqueness, r_lr_tol;
  Runtime defaults;  // width/height 0: they come from the images

  template <class Cfg>
  static ConfigInfo of() {
    ConfigInfo c;
    c.name = Cfg::Name;
    c.description = Cfg::Description;
    c.max_width = Cfg::MaxWidth;
    c.max_height = Cfg::MaxHeight;
    c.max_disp = Cfg::MaxDisp;
    c.disp_step = Cfg::DispStep;
    c.census_w = Cfg::CensusW;
    c.census_h = Cfg::CensusH;
    c.census_bits = Cfg::CensusBits;
    c.census_pattern = Cfg::PatternName;
    c.cost = Cfg::CostName;
    c.cost_max = Cfg::CostMax;
    c.cost_bits = Cfg::CostW;
    c.num_paths = Cfg::NumPaths;
    c.full_frame_stripes = Cfg::FullFrameStripes;
    c.stripe_rows = Cfg::StripeRows;
    c.stripe_overlap = Cfg::StripeOverlap;
    c.stripe_buf_rows = Cfg::StripeBufRows;
    c.path_cost_bits = Cfg::PathCostW;
    c.p2_max = Cfg::P2Max;
    c.fwd_cost_bits = Cfg::FwdCostW;
    c.agg_cost_bits = Cfg::AggCostW;
    c.r_width = {Cfg::Range_width.lo, Cfg::Range_width.hi};
    c.r_height = {Cfg::Range_height.lo, Cfg::Range_height.hi};
    c.r_num_disp = {Cfg::Range_num_disp.lo, Cfg::Range_num_disp.hi};
    c.r_p1 = {Cfg::Range_p1.lo, Cfg::Range_p1.hi};
    c.r_p2 = {Cfg::Range_p2.lo, Cfg::Range_p2.hi};
    c.r_uniqueness = {Cfg::Range_uniqueness.lo, Cfg::Range_uniqueness.hi};
    c.r_lr_tol = {Cfg::Range_lr_tol.lo, Cfg::Range_lr_tol.hi};
    using D = typename Cfg::Defaults;
    c.defaults.num_disp = D::num_disp;
    c.defaults.p1 = D::p1;
    c.defaults.p2 = D::p2;
    c.defaults.p2_adaptive = D::p2_adaptive;
    c.defaults.uniqueness = D::uniqueness;
    c.defaults.lr_check = D::lr_check;
    c.defaults.lr_tol = D::lr_tol;
    c.defaults.subpixel = D::subpixel;
    c.defaults.median = D::median;
    c.defaults.fill = D::fill;
    return c;
  }
};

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
  long long reorder = 0;         // disparity reorder buffer (one stripe)
  long long post = 0;            // LR check, median and fill line buffers
  long long total() const { return census_lines + path_lines + stripe_buffer + reorder + post; }
  long long whole_frame_cost_volume = 0;  // what full-frame SGM of the same size stores instead
};
MemoryBits memory_bits(const ConfigInfo& cfg, int w = 0, int nd = 0, int h = 0);

}  // namespace csgm
