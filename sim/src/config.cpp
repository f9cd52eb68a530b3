// --config / --set resolution, frame-size checks with configuration suggestions, engine lookup.
#include "csgm/sim/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "csgm/sim/builtin_engines.hpp"
#include "csgm/sim/io.hpp"

namespace fs = std::filesystem;

namespace csgm::sim {

namespace {

const char* kCompileTime =
    "structural parameters are compile-time: add a configuration to scripts/params/csgm_params.toml and rebuild";

bool is_bool_key(const std::string& k) {
  const RuntimeKey* r = find_runtime_key(k);
  return r && r->bool_field;
}

bool is_structural(const std::string& k) {
  const auto& s = structural_keys();
  return std::find(s.begin(), s.end(), k) != s.end();
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// A value set from a file or --set.  `where` prefixes messages ("--set", "config file 'x' [defaults]").
void apply(ResolvedConfig& r, const std::string& key, const std::string& value, const std::string& where) {
  const ConfigInfo& c = *r.cfg;
  if (key == "width" || key == "height")
    throw InputError(where + ": " + key + " cannot be set; the frame size comes from the images");
  if (is_structural(key))
    throw InputError(where + ": '" + key + "' is a structural parameter of configuration '" + c.name + "' (" + key + " = " +
                     structural_value(c, key) + "); " + kCompileTime);
  std::string err = set_value(c, r.rt, key, value);
  if (!err.empty()) {
    if (key == "num_disp") {
      char* end = nullptr;
      const long nd = std::strtol(value.c_str(), &end, 10);
      if (*end == '\0' && nd > c.max_disp) {
        const ConfigInfo* f = fitting_config(0, 0, int(nd));
        err += f ? "; configuration '" + f->name + "' allows up to " + std::to_string(f->max_disp) + " (--config " + f->name + ")"
                 : "; no built configuration has that many disparities";
      }
    }
    throw InputError(where + ": " + err);
  }
  r.overrides.emplace_back(key, value);
  if (key == "num_disp") r.num_disp_set = true;
}

std::string toml_text(const toml::node& v, bool& ok) {
  ok = true;
  if (auto i = v.as_integer()) return std::to_string(i->get());
  if (auto b = v.as_boolean()) return b->get() ? "true" : "false";
  if (auto s = v.as_string()) return s->get();
  if (auto f = v.as_floating_point()) {
    std::ostringstream os;
    os << f->get();
    return os.str();
  }
  ok = false;
  return "";
}

void read_config_file(ResolvedConfig& r, const std::string& path) {
  toml::table tbl;
  try {
    tbl = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "config file '" << path << "' is not valid TOML: " << e.description() << " (line " << e.source().begin.line
       << ", column " << e.source().begin.column << ")";
    throw InputError(os.str());
  }
  const std::string where = "config file '" + path + "'";
  const toml::node* base = tbl.get("base");
  if (!base || !base->is_string())
    throw InputError(where + " has no base = \"NAME\" naming a built configuration (built: " + config_names() + ")");
  const std::string base_name = base->as_string()->get();
  r.cfg = find_config(base_name);
  if (!r.cfg) throw InputError(where + ": base = \"" + base_name + "\" is not a built configuration (built: " + config_names() + ")");
  r.rt = r.cfg->defaults;
  r.source = path;
  // structural keys first: they may repeat the base, never change it
  std::vector<std::pair<std::string, std::string>> differing;
  for (auto&& [k, v] : tbl) {
    const std::string key(k.str());
    if (key == "base" || key == "description" || key == "defaults") continue;
    if (!is_structural(key)) {
      std::string known;
      for (const auto& s : structural_keys()) known += ", " + s;
      throw InputError(where + ": unknown key '" + key + "' (allowed: base, description, [defaults]" + known + ")");
    }
    bool ok = false;
    const std::string val = toml_text(v, ok);
    if (!ok) throw InputError(where + ": " + key + " must be a number or a string");
    if (val != structural_value(*r.cfg, key)) differing.emplace_back(key, val);
  }
  if (!differing.empty()) {
    std::string list;
    for (const auto& [k, v] : differing)
      list += (list.empty() ? "" : ", ") + k + " = " + v + " (base '" + r.cfg->name + "' has " + structural_value(*r.cfg, k) + ")";
    std::string hint;
    for (const auto& c : all_configs()) {
      bool match = true;
      for (auto&& [k, v] : tbl) {
        const std::string key(k.str());
        if (!is_structural(key)) continue;
        bool ok = false;
        if (toml_text(v, ok) != structural_value(c, key)) match = false;
      }
      if (match) {
        hint = "; configuration '" + c.name + "' has these values: use base = \"" + c.name + "\"";
        break;
      }
    }
    throw InputError(where + ": " + list + ": " + kCompileTime + hint);
  }
  if (const toml::node* d = tbl.get("defaults")) {
    if (!d->is_table()) throw InputError(where + ": 'defaults' must be a table ([defaults])");
    for (auto&& [k, v] : *d->as_table()) {
      const std::string key(k.str());
      bool ok = false;
      const std::string val = toml_text(v, ok);
      if (!ok) throw InputError(where + " [defaults]: " + key + " must be a number, a boolean or a string");
      apply(r, key, val, where + " [defaults]");
    }
  }
}

}  // namespace

const std::vector<std::string>& structural_keys() {
#define CSGM_STRUCT_KEY_NAME(k) #k,
  static const std::vector<std::string> k = {CSGM_FOR_EACH_STRUCT_KEY(CSGM_STRUCT_KEY_NAME)};
#undef CSGM_STRUCT_KEY_NAME
  return k;
}

std::string structural_value(const ConfigInfo& c, const std::string& k) {
  if (k == "max_width") return std::to_string(c.max_width);
  if (k == "max_height") return std::to_string(c.max_height);
  if (k == "max_disp") return std::to_string(c.max_disp);
  if (k == "disp_step") return std::to_string(c.disp_step);
  if (k == "census_w") return std::to_string(c.census_w);
  if (k == "census_h") return std::to_string(c.census_h);
  if (k == "census_pattern") return c.census_pattern;
  if (k == "cost") return c.cost;
  if (k == "paths") return std::to_string(c.num_paths);
  if (k == "stripe_height") return c.full_frame_stripes ? "full" : std::to_string(c.stripe_rows);
  if (k == "stripe_overlap") return std::to_string(c.stripe_overlap);
  if (k == "path_cost_bits") return std::to_string(c.path_cost_bits);
  if (k == "min_disp_limit") return std::to_string(c.min_disp_limit);
  if (k == "rows_interleave") return std::to_string(c.rows_interleave);
  if (k == "fwd_bits") return std::to_string(c.fwd_bits);
  if (k == "fwd_shift") return std::to_string(c.fwd_shift);
  if (k == "lanes") return std::to_string(c.lanes);
  return "";
}

ResolvedConfig resolve_config(const std::string& arg, const std::vector<std::string>& sets) {
  ResolvedConfig r;
  if (const ConfigInfo* c = find_config(arg)) {
    r.cfg = c;
    r.rt = c->defaults;
    r.source = c->name;
  } else {
    std::error_code ec;
    if (!fs::is_regular_file(arg, ec)) {
      if (fs::exists(arg, ec)) throw InputError("--config '" + arg + "' is not a file");
      throw InputError("--config '" + arg + "' is neither a built configuration (built: " + config_names() +
                       ") nor an existing file");
    }
    read_config_file(r, arg);
  }
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + s + "': expected key=value (keys: width and height come from the images; " + [] {
        std::string k;
        for (const auto& key : runtime_keys())
          if (key != "width" && key != "height") k += (k.empty() ? "" : ", ") + key;
        return k;
      }() + ")");
    apply(r, s.substr(0, eq), s.substr(eq + 1), "--set");
  }
  return r;
}

const ConfigInfo* fitting_config(int w, int h, int nd) {
  const ConfigInfo* best = nullptr;
  auto area = [](const ConfigInfo* c) { return static_cast<long long>(c->max_width) * c->max_height; };
  for (const auto& c : all_configs()) {
    if ((w > 0 && (w > c.max_width || w < c.census_w)) || (h > 0 && (h > c.max_height || h < c.census_h))) continue;
    if (nd > 0 && (nd > c.max_disp || nd % c.disp_step != 0)) continue;
    if (!best || area(&c) < area(best) || (area(&c) == area(best) && c.max_disp < best->max_disp)) best = &c;
  }
  return best;
}

void check_frame_fits(const ConfigInfo& c, int w, int h, const std::string& what, double scale, int file_w, int file_h) {
  if (w < c.census_w || h < c.census_h)
    throw InputError(what + " is " + size_text(w, h) + ", smaller than the " + size_text(c.census_w, c.census_h) +
                     " census window of configuration '" + c.name + "'");
  if (w > c.max_width || h > c.max_height) {
    const ConfigInfo* f = fitting_config(w, h, 0);
    // the largest power-of-two shrink of the --scale given that makes the file fit this configuration
    if (file_w <= 0 || file_h <= 0 || !(scale > 0)) file_w = w, file_h = h, scale = 1.0;
    double s = scale * 0.5;
    while (s > scale / 64 && (std::lround(file_w * s) > c.max_width || std::lround(file_h * s) > c.max_height)) s /= 2;
    std::ostringstream shrink;
    shrink << "shrink the images with --scale (--scale " << s << " fits '" << c.name << "')";
    std::string hint = f ? "use --config " + f->name + " (up to " + size_text(f->max_width, f->max_height) + ", " +
                               std::to_string(f->max_disp) + " disparities) or " + shrink.str()
                         : "no built configuration holds it: " + shrink.str() +
                               ", or add a configuration to scripts/params/csgm_params.toml and rebuild";
    throw InputError(what + " is " + size_text(w, h) + " but configuration '" + c.name + "' holds at most " +
                     size_text(c.max_width, c.max_height) + "; " + hint);
  }
}

void finish_runtime(const ConfigInfo& c, Runtime& rt, int w, int h) {
  rt.width = w;
  rt.height = h;
  std::string err = validate(c, rt);
  if (!err.empty()) {
    std::replace(err.begin(), err.end(), '\n', ';');
    throw InputError("configuration '" + c.name + "': " + err);
  }
}

int num_disp_for_gt(const ConfigInfo& c, double max_gt, const std::string& pair) {
  const int step = c.disp_step;
  // in double: max_gt comes from a file (info.txt max_gt_disparity) and may be any finite number
  const double nd = std::max<double>(step, (std::floor(max_gt / step) + 1) * step);
  if (!(nd <= c.max_disp)) {
    const ConfigInfo* f = nd < 1e9 ? fitting_config(0, 0, static_cast<int>(nd)) : nullptr;
    std::ostringstream os;
    os << "pair '" << pair << "' has GT disparities up to " << max_gt << ", which needs num_disp = " << nd
       << " but configuration '" << c.name << "' has at most " << c.max_disp << "; ";
    if (f)
      os << "use --config " << f->name << " (up to " << f->max_disp << " disparities)";
    else
      os << "no built configuration has that many disparities";
    os << ", or evaluate that pair on its own";
    throw InputError(os.str());
  }
  return static_cast<int>(nd);
}

std::unique_ptr<Engine> open_engine(const std::string& kind, const ConfigInfo& c) {
  const auto& known = all_engine_kinds();
  const auto built = engine_kinds();
  std::string built_list;
  for (const auto& k : built) built_list += (built_list.empty() ? "" : ", ") + k;
  if (std::find(known.begin(), known.end(), kind) == known.end()) {
    std::string k;
    for (const auto& e : known) k += (k.empty() ? "" : ", ") + e;
    throw InputError("unknown engine '" + kind + "' (engines: " + k + "; built into this csgm: " + built_list + ")");
  }
  if (std::find(built.begin(), built.end(), kind) == built.end())
    throw InputError("engine '" + kind + "' is not built into this csgm (built: " + built_list + "); " + engine_build_hint(kind));
  std::unique_ptr<Engine> e;
  try {
    e = make_engine(kind, c.name);
  } catch (const std::exception& ex) {
    throw InputError("engine '" + kind + "' for configuration '" + c.name + "' cannot be created: " + ex.what());
  }
  if (!e)
    throw InputError("engine '" + kind + "' has no build of configuration '" + c.name + "'" +
                     (kind == "rtl" ? " (Verilated configurations are set by CSGM_RTL_CONFIGS)" : ""));
  return e;
}

nlohmann::ordered_json config_json(const ConfigInfo& c) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  j["description"] = c.description;
  nlohmann::ordered_json s;
  for (const auto& k : structural_keys()) {  // numbers as numbers, words ("dense", "full") as strings
    const std::string v = structural_value(c, k);
    if (!v.empty() && v.find_first_not_of("0123456789") == std::string::npos)
      s[k] = std::stoi(v);
    else
      s[k] = v;
  }
  j["structural"] = s;
  nlohmann::ordered_json d;
  d["census_bits"] = c.census_bits;
  d["cost_max"] = c.cost_max;
  d["cost_bits"] = c.cost_bits;
  d["stripe_rows"] = c.stripe_rows;
  d["stripe_buf_rows"] = c.stripe_buf_rows;
  d["p2_max"] = c.p2_max;
  d["fwd_cost_bits"] = c.fwd_cost_bits;
  d["agg_cost_bits"] = c.agg_cost_bits;
  j["derived"] = d;
  return j;
}

nlohmann::ordered_json runtime_json(const Runtime& rt) {
  nlohmann::ordered_json j;
  for (const auto& k : runtime_keys()) {
    const std::string v = get_value(rt, k);
    if (is_bool_key(k))
      j[k] = v == "true";
    else
      j[k] = std::stoi(v);
  }
  return j;
}

}  // namespace csgm::sim
