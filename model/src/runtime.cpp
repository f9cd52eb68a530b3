// Runtime parameter validation and the configuration registry.
#include "csgm/runtime.hpp"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <sstream>

namespace csgm {

const std::vector<ConfigInfo>& all_configs() {
  static const std::vector<ConfigInfo> list = [] {
    std::vector<ConfigInfo> v;
#define CSGM_ADD_CONFIG(C) v.push_back(ConfigInfo::of<params::C>());
    CSGM_FOR_EACH_CONFIG(CSGM_ADD_CONFIG)
#undef CSGM_ADD_CONFIG
    return v;
  }();
  return list;
}

const ConfigInfo* find_config(const std::string& name) {
  for (const auto& c : all_configs())
    if (c.name == name) return &c;
  return nullptr;
}

std::string config_names() {
  std::string s;
  for (const auto& c : all_configs()) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

const std::vector<std::string>& runtime_keys() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v;
    for (const auto& key : runtime_key_table()) v.push_back(key.name);
    return v;
  }();
  return k;
}

namespace {

void check_range(std::ostringstream& os, const char* key, int v, IntRange r, const char* extra = "") {
  if (v < r.lo || v > r.hi) os << key << " = " << v << " is out of range (allowed: " << r.lo << ".." << r.hi << extra << ")\n";
}

bool parse_int(const std::string& s, int& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end == s.c_str() || *end != '\0' || v < INT_MIN || v > INT_MAX) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_bool(const std::string& s, bool& out) {
  if (s == "1" || s == "true" || s == "on" || s == "yes") return out = true, true;
  if (s == "0" || s == "false" || s == "off" || s == "no") return out = false, true;
  return false;
}

}  // namespace

std::string validate(const ConfigInfo& c, const Runtime& rt) {
  std::ostringstream os;
  check_range(os, "width", rt.width, c.r_width, ", the census window width up to max_width");
  check_range(os, "height", rt.height, c.r_height, ", the census window height up to max_height");
  std::string step = ", a multiple of " + std::to_string(c.disp_step);
  check_range(os, "num_disp", rt.num_disp, c.r_num_disp, step.c_str());
  if (rt.num_disp >= c.r_num_disp.lo && rt.num_disp <= c.r_num_disp.hi && rt.num_disp % c.disp_step != 0)
    os << "num_disp = " << rt.num_disp << " is not allowed by configuration '" << c.name << "' (allowed: "
       << c.r_num_disp.lo << ".." << c.r_num_disp.hi << " in steps of " << c.disp_step << ")\n";
  check_range(os, "p1", rt.p1, c.r_p1);
  check_range(os, "p2", rt.p2, c.r_p2, ", so that cost + P2 fits path_cost_bits");
  if (rt.p1 > rt.p2) os << "p1 = " << rt.p1 << " exceeds p2 = " << rt.p2 << " (allowed: p1 <= p2)\n";
  check_range(os, "uniqueness", rt.uniqueness, c.r_uniqueness, " percent");
  check_range(os, "lr_tol", rt.lr_tol, c.r_lr_tol);
  check_range(os, "min_disp", rt.min_disp, c.r_min_disp, ", -min_disp_limit..min_disp_limit of the configuration");
  std::string s = os.str();
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string set_value(const ConfigInfo& c, Runtime& rt, const std::string& key, const std::string& value) {
  if (const RuntimeKey* k = find_runtime_key(key)) {
    if (k->int_field) {
      int v = 0;
      IntRange r = c.*(k->range);
      if (!parse_int(value, v))
        return key + " = '" + value + "' is not an integer (allowed: " + std::to_string(r.lo) + ".." +
               std::to_string(r.hi) + ")";
      if (v < r.lo || v > r.hi)
        return key + " = " + value + " is out of range (allowed: " + std::to_string(r.lo) + ".." +
               std::to_string(r.hi) + " in configuration '" + c.name + "')";
      if (key == "num_disp" && v % c.disp_step != 0)
        return "num_disp = " + value + " is not allowed by configuration '" + c.name + "' (allowed: " +
               std::to_string(r.lo) + ".." + std::to_string(r.hi) + " in steps of " + std::to_string(c.disp_step) +
               ")";
      rt.*(k->int_field) = v;
      return "";
    }
    bool v = false;
    if (!parse_bool(value, v)) return key + " = '" + value + "' is not a switch (allowed: true/false, on/off, 1/0)";
    rt.*(k->bool_field) = v;
    return "";
  }
  std::string known;
  for (const auto& k : runtime_keys()) known += (known.empty() ? "" : ", ") + k;
  return "unknown parameter '" + key + "' (known: " + known + ")";
}

std::string get_value(const Runtime& rt, const std::string& key) {
  const RuntimeKey* k = find_runtime_key(key);
  if (!k) return "";
  if (k->int_field) return std::to_string(rt.*(k->int_field));
  return rt.*(k->bool_field) ? "true" : "false";
}

MemoryBits memory_bits(const ConfigInfo& c, int w, int nd, int h) {
  MemoryBits m;
  const long long W = w > 0 ? w : c.max_width;
  const long long D = nd > 0 ? nd : c.max_disp;
  const long long H = h > 0 ? h : c.max_height;
  // census: CensusH-1 grey rows per image (the current row streams in)
  m.census_lines = 2LL * (c.census_h - 1) * W * 8;
  // vertical and diagonal paths keep the previous row of L_r (plus its minimum) and of the grey
  // image, once per pass; LR/RL only keep one pixel (registers, not counted).
  const long long vert_paths_per_pass = c.num_paths == 8 ? 3 : 1;
  m.path_lines = 2LL * (vert_paths_per_pass * W * (D * c.path_cost_bits + c.path_cost_bits) + W * 8);
  // stripe buffer, every pixel of the backward pass: the forward sum per lane, the grey value, and
  // the two census words (census: C is recomputed from them) or C per lane (SAD); docs/rtl.md
  const long long cost_src = c.cost == "census" ? 2LL * c.census_bits : D * c.cost_bits;
  // (fwd_bits > 0: q bits per lane and min_d F once per pixel, docs/fixed_point.md s6)
  const long long fwd = D * c.fwd_store_bits + (c.fwd_bits > 0 ? c.fwd_cost_bits : 0);
  m.stripe_buffer = static_cast<long long>(c.stripe_buf_rows) * W * (fwd + 8 + cost_src);
  // reorder: one stripe of index words in StoredWordW bits with the 8-bit confidence (docs/rtl.md,
  // "Stored word width of reorder, fill and median")
  const long long sw = c.stored_word_bits;
  m.reorder = static_cast<long long>(c.stripe_rows) * W * (sw + 8);
  // fill: row A {confidence, word}, row B {confidence, "x invalid", nearest valid word at or right};
  // median: row yi-2 word, row yi-1 word and payload {confidence, unfilled word}.  The LR check keeps
  // a window of MaxDisp entries in registers, no row.
  m.post = W * (sw + 8) + W * (sw + 9) + W * (sw + (sw + 8) + sw);
  // adaptive P2: one path-cost word per grey difference 0..255
  m.p2_table = 256LL * c.path_cost_bits;
  // lane folding (lanes < max_disp): csgm_wta_fold reads a pixel's beats a second time from a buffer
  // of LaneGroups slots of Lanes aggregated costs and their active bits (docs/rtl.md, "Folded WTA")
  m.wta_beats = c.lane_groups > 1 ? static_cast<long long>(c.max_disp) * (c.agg_cost_bits + 1) : 0;
  m.whole_frame_cost_volume = H * W * D * (c.cost_bits + c.fwd_cost_bits);
  return m;
}

}  // namespace csgm
