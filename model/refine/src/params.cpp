// csgm::refine::Params: validation, key=value setting and reading back (docs/refine.md lists the keys).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "csgm/refine.hpp"

namespace csgm::refine {

namespace {

enum class Kind { Int, Real, Bool, Seg, Seed };

struct Key {
  const char* name;
  Kind kind;
  double lo, hi;       // inclusive range (Int, Real, Seed)
  bool lo_open;        // Real: lo excluded
  const char* extra;   // extra rule, "" if none
  std::function<double&(Params&)> real;  // Real
  std::function<int&(Params&)> integer;  // Int
  std::function<bool&(Params&)> flag;    // Bool
};

const std::vector<Key>& keys() {
  static const std::vector<Key> k = [] {
    std::vector<Key> v;
    auto I = [&](const char* n, int lo, int hi, const char* extra, std::function<int&(Params&)> f) {
      v.push_back(Key{n, Kind::Int, double(lo), double(hi), false, extra, nullptr, std::move(f), nullptr});
    };
    auto R = [&](const char* n, double lo, double hi, bool lo_open, std::function<double&(Params&)> f) {
      v.push_back(Key{n, Kind::Real, lo, hi, lo_open, "", std::move(f), nullptr, nullptr});
    };
    auto B = [&](const char* n, std::function<bool&(Params&)> f) {
      v.push_back(Key{n, Kind::Bool, 0, 1, false, "", nullptr, nullptr, std::move(f)});
    };
    v.push_back(Key{"segmentation", Kind::Seg, 0, 0, false, "", nullptr, nullptr, nullptr});
    I("conf_threshold", 0, 256, "", [](Params& p) -> int& { return p.conf_threshold; });
    R("doubt_share", 0, 1, false, [](Params& p) -> double& { return p.doubt_share; });
    I("texture_window", 3, 31, "odd", [](Params& p) -> int& { return p.texture_window; });
    R("texture_threshold", 0, 128, false, [](Params& p) -> double& { return p.texture_threshold; });
    R("ms_spatial", 0, 100, true, [](Params& p) -> double& { return p.ms_spatial; });
    R("ms_range", 0, 255, true, [](Params& p) -> double& { return p.ms_range; });
    I("ms_levels", 0, 4, "", [](Params& p) -> int& { return p.ms_levels; });
    I("seg_tolerance", 0, 255, "", [](Params& p) -> int& { return p.seg_tolerance; });
    I("ensemble", 1, 3, "", [](Params& p) -> int& { return p.ensemble; });
    I("ensemble_tolerance_2", 0, 255, "", [](Params& p) -> int& { return p.ensemble_tolerance_2; });
    I("ensemble_tolerance_3", 0, 255, "", [](Params& p) -> int& { return p.ensemble_tolerance_3; });
    I("merge_below", 0, 1 << 24, "", [](Params& p) -> int& { return p.merge_below; });
    I("min_segment", 1, 1 << 24, "", [](Params& p) -> int& { return p.min_segment; });
    B("merge_unsupported", [](Params& p) -> bool& { return p.merge_unsupported; });
    R("merge_max_color", 0, 1e6, false, [](Params& p) -> double& { return p.merge_max_color; });
    R("texture_gain", 0, 255, true, [](Params& p) -> double& { return p.texture_gain; });
    B("support_from_final", [](Params& p) -> bool& { return p.support_from_final; });
    I("min_support", 3, 1 << 24, "", [](Params& p) -> int& { return p.min_support; });
    R("min_support_ratio", 0, 1, false, [](Params& p) -> double& { return p.min_support_ratio; });
    I("ransac_iterations", 1, 100000, "", [](Params& p) -> int& { return p.ransac_iterations; });
    R("inlier_threshold", 0, 64, true, [](Params& p) -> double& { return p.inlier_threshold; });
    R("min_inlier_ratio", 0, 1, false, [](Params& p) -> double& { return p.min_inlier_ratio; });
    R("max_slant", 0, 16, false, [](Params& p) -> double& { return p.max_slant; });
    R("max_residual", 0, 64, true, [](Params& p) -> double& { return p.max_residual; });
    R("split_jump", 0, 64, false, [](Params& p) -> double& { return p.split_jump; });
    I("local_radius", 0, 64, "", [](Params& p) -> int& { return p.local_radius; });
    R("local_agree", 0, 1, false, [](Params& p) -> double& { return p.local_agree; });
    v.push_back(Key{"seed", Kind::Seed, 0, 4294967295.0, false, "", nullptr, nullptr, nullptr});
    B("replace_untextured", [](Params& p) -> bool& { return p.replace_untextured; });
    return v;
  }();
  return k;
}

const Key* find_key(const std::string& name) {
  for (const Key& k : keys())
    if (name == k.name) return &k;
  return nullptr;
}

std::string range_text(const Key& k) {
  std::ostringstream os;
  switch (k.kind) {
    case Kind::Int: os << "an integer in [" << k.lo << ", " << k.hi << "]" << (*k.extra ? std::string(", ") + k.extra : ""); break;
    case Kind::Real: os << "a number in " << (k.lo_open ? "(" : "[") << k.lo << ", " << k.hi << "]"; break;
    case Kind::Bool: os << "true or false"; break;
    case Kind::Seg: os << "color or texture"; break;
    case Kind::Seed: os << "an integer in [0, 4294967295]"; break;
  }
  return os.str();
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// The problem with one key's current value, or "".
std::string check(const Key& k, Params& p) {
  if (k.kind == Kind::Int) {
    const int v = k.integer(p);
    const bool odd_bad = std::string(k.extra) == "odd" && v % 2 == 0;
    if (v < k.lo || v > k.hi || odd_bad)
      return std::string(k.name) + " = " + std::to_string(v) + " is out of range: must be " + range_text(k);
  } else if (k.kind == Kind::Real) {
    const double v = k.real(p);
    if (!std::isfinite(v) || v < k.lo || (k.lo_open && v == k.lo) || v > k.hi)
      return std::string(k.name) + " = " + fmt(v) + " is out of range: must be " + range_text(k);
  }
  return "";
}

}  // namespace

const char* segmentation_name(Segmentation s) { return s == Segmentation::Color ? "color" : "texture"; }

const std::vector<std::string>& param_keys() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> r;
    for (const Key& k : keys()) r.push_back(k.name);
    return r;
  }();
  return v;
}

std::string validate(const Params& in) {
  Params p = in;  // the accessors hand out references
  std::string out;
  for (const Key& k : keys()) {
    const std::string m = check(k, p);
    if (!m.empty()) out += (out.empty() ? "" : "\n") + m;
  }
  return out;
}

std::string set_value(Params& p, const std::string& key, const std::string& value) {
  const Key* k = find_key(key);
  if (!k) {
    std::string known;
    for (const auto& n : param_keys()) known += (known.empty() ? "" : ", ") + n;
    return "unknown refine parameter '" + key + "' (known: " + known + ")";
  }
  const std::string bad = std::string(key) + " = '" + value + "' is not valid: must be " + range_text(*k);
  switch (k->kind) {
    case Kind::Seg:
      if (value == "color" || value == "colour") p.segmentation = Segmentation::Color;
      else if (value == "texture") p.segmentation = Segmentation::Texture;
      else return bad;
      return "";
    case Kind::Bool:
      if (value == "true" || value == "1" || value == "on") k->flag(p) = true;
      else if (value == "false" || value == "0" || value == "off") k->flag(p) = false;
      else return bad;
      return "";
    case Kind::Seed: {
      if (value.empty() || value[0] == '-') return bad;
      char* end = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(value.c_str(), &end, 10);
      if (errno || *end || v > 4294967295ULL) return bad;
      p.seed = static_cast<uint32_t>(v);
      return "";
    }
    case Kind::Int: {
      char* end = nullptr;
      errno = 0;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || errno || *end || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        return bad;
      Params t = p;
      k->integer(t) = static_cast<int>(v);
      if (!check(*k, t).empty()) return check(*k, t);
      p = t;
      return "";
    }
    case Kind::Real: {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(value.c_str(), &end);
      if (value.empty() || errno || *end) return bad;
      Params t = p;
      k->real(t) = v;
      if (!check(*k, t).empty()) return check(*k, t);
      p = t;
      return "";
    }
  }
  return bad;
}

std::string get_value(const Params& in, const std::string& key) {
  const Key* k = find_key(key);
  if (!k) throw std::invalid_argument("unknown refine parameter '" + key + "'");
  Params p = in;
  switch (k->kind) {
    case Kind::Seg: return segmentation_name(p.segmentation);
    case Kind::Bool: return k->flag(p) ? "true" : "false";
    case Kind::Seed: return std::to_string(p.seed);
    case Kind::Int: return std::to_string(k->integer(p));
    case Kind::Real: return fmt(k->real(p));
  }
  return "";
}

const char* fit_status_name(FitStatus s) {
  switch (s) {
    case FitStatus::Ok: return "ok";
    case FitStatus::Ignored: return "ignored";
    case FitStatus::TooLittleSupport: return "too_little_support";
    case FitStatus::TooFewInliers: return "too_few_inliers";
    case FitStatus::TooSlanted: return "too_slanted";
    case FitStatus::ResidualTooLarge: return "residual_too_large";
    case FitStatus::Degenerate: return "degenerate";
  }
  return "?";
}

}  // namespace csgm::refine
