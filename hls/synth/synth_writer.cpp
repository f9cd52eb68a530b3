// csgm::synth::write_inputs: the templates of hls/synth/templates filled in for one configuration.
#include "synth_writer.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "csgm/runtime.hpp"
#include "csgm_params.hpp"
#include "ip_writer.hpp"
#include "synth_files.hpp"
#include "synth_templates.hpp"

#ifndef CSGM_SYNTH_SOURCE_DIR
#define CSGM_SYNTH_SOURCE_DIR ""
#endif
#ifndef CSGM_SYNTH_GEN_DIR
#define CSGM_SYNTH_GEN_DIR ""
#endif

namespace fs = std::filesystem;

namespace csgm::synth {

std::string default_source_dir() { return CSGM_SYNTH_SOURCE_DIR; }
std::string default_gen_dir() { return CSGM_SYNTH_GEN_DIR; }

namespace {

/// The struct name of a configuration in csgm_params.hpp (scripts/params/gen_params.py camel()).
std::string camel(const std::string& name) {
  std::string s;
  bool up = true;
  for (char c : name) {
    if (c == '_' || c == '-') {
      up = true;
      continue;
    }
    s += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) s = "C" + s;
  return s;
}


bool write_file(const fs::path& p, const std::string& text, std::string& err) {
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  if (!f || !(f << text) || !(f.flush())) {
    err = "cannot write " + p.string();
    return false;
  }
  return true;
}

std::string fill(const std::string& tpl, const std::map<std::string, std::string>& vars, std::string& err) {
  std::string out;
  size_t i = 0;
  while (i < tpl.size()) {
    const size_t a = tpl.find('@', i);
    if (a == std::string::npos) {
      out += tpl.substr(i);
      break;
    }
    const size_t b = tpl.find('@', a + 1);
    const std::string key = b == std::string::npos ? "" : tpl.substr(a + 1, b - a - 1);
    const bool is_key = !key.empty() && std::regex_match(key, std::regex("[A-Z][A-Z0-9_]*"));
    if (!is_key) {
      out += tpl.substr(i, a - i + 1);
      i = a + 1;
      continue;
    }
    auto it = vars.find(key);
    if (it == vars.end()) {
      err = "template placeholder @" + key + "@ has no value";
      return "";
    }
    out += tpl.substr(i, a - i) + it->second;
    i = b + 1;
  }
  return out;
}

/// The files of rtl/csgm_top.f (relative to rtl/), in order.
bool rtl_sources(const fs::path& src, std::vector<fs::path>& files, std::string& err) {
  err = read_source_list(src / "rtl", "csgm_top.f", files);
  return err.empty();
}

bool declares_module(const std::vector<fs::path>& files, const std::string& top) {
  const std::regex rx("(^|\\n)\\s*module\\s+" + top + "\\b");
  for (const auto& f : files) {
    std::string t;
    if (read_file(f, t) && std::regex_search(t, rx)) return true;
  }
  return false;
}

std::string memory_table(const ConfigInfo& c) {
  const MemoryBits m = memory_bits(c);
  char buf[2048];
  auto kbit = [](long long b) { return static_cast<double>(b) / 1024.0; };
  std::snprintf(buf, sizeof buf,
                "  census line buffers     %12lld bits  %10.1f kbit\n"
                "  path line buffers       %12lld bits  %10.1f kbit\n"
                "  stripe buffer           %12lld bits  %10.1f kbit\n"
                "  reorder buffer          %12lld bits  %10.1f kbit\n"
                "  LR check, fill, median  %12lld bits  %10.1f kbit\n"
                "  total                   %12lld bits  %10.1f kbit\n"
                "  (whole-frame SGM would store %lld bits, %.1f kbit, instead of the stripe buffer)",
                m.census_lines, kbit(m.census_lines), m.path_lines, kbit(m.path_lines), m.stripe_buffer,
                kbit(m.stripe_buffer), m.reorder, kbit(m.reorder), m.post, kbit(m.post), m.total(), kbit(m.total()),
                m.whole_frame_cost_volume, kbit(m.whole_frame_cost_volume));
  return buf;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

bool has_uram(const std::string& part) {
  // UltraScale+ devices with UltraRAM: Zynq UltraScale+ EV/EG (xczu), Virtex / Kintex UltraScale+
  return part.rfind("xczu", 0) == 0 || part.rfind("xcvu", 0) == 0 || part.rfind("xcku", 0) == 0;
}

}  // namespace

bool read_file(const fs::path& p, std::string& out) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  out = ss.str();
  return true;
}

std::string read_source_list(const fs::path& rtl_dir, const std::string& list, std::vector<fs::path>& files) {
  const fs::path f = rtl_dir / list;
  std::string text;
  if (!read_file(f, text)) return "cannot read " + f.string();
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t c = line.find("//");
    if (c != std::string::npos) line.erase(c);
    const size_t a = line.find_first_not_of(" \t\r"), b = line.find_last_not_of(" \t\r");
    if (a == std::string::npos) continue;
    line = line.substr(a, b - a + 1);
    const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : rtl_dir / line;
    if (!fs::exists(p)) return f.string() + " lists " + line + ", which does not exist";
    files.push_back(fs::weakly_canonical(p));
  }
  return "";
}

Result write_inputs(const Options& o) {
  Result r;
  auto fail = [&r](const std::string& e) {
    r.error = e;
    return r;
  };
  const ConfigInfo* c = find_config(o.config);
  if (!c) return fail("no configuration '" + o.config + "' (built: " + config_names() + ")");
  if (o.out_dir.empty()) return fail("no output folder given");
  const fs::path src = o.source_dir.empty() ? fs::path(default_source_dir()) : fs::path(o.source_dir);
  const fs::path gen = o.gen_dir.empty() ? fs::path(default_gen_dir()) : fs::path(o.gen_dir);
  const fs::path pkg = gen / c->name / "csgm_params_pkg.sv", tcl = gen / c->name / "csgm_params.tcl",
                 hpp = gen / "csgm_params.hpp";
  for (const auto& p : {pkg, tcl, hpp})
    if (!fs::exists(p)) return fail("generated parameter file " + p.string() + " not found (build the project first)");
  if (!fs::exists(src / "hls" / "top" / "csgm_top.cpp")) return fail("sources not found under " + src.string());

  // part and clock
  std::string part_expr, part;
  if (o.part.empty() || o.part == "xcup") {
    part_expr = "$PartXcup";
    part = params::SynthPartXcup;
  } else if (o.part == "xc7") {
    part_expr = "$PartXc7";
    part = params::SynthPartXc7;
  } else {
    if (!std::regex_match(o.part, std::regex("[A-Za-z0-9_.-]+"))) return fail("part '" + o.part + "' is not a part name");
    part_expr = o.part;
    part = o.part;
  }
  if (o.clock_ns < 0 || o.clock_ns > 1000) return fail("clock period " + std::to_string(o.clock_ns) + " ns is not in 0..1000");
  const double clk = o.clock_ns > 0 ? o.clock_ns : params::SynthClockNs;
  char clk_txt[32];
  std::snprintf(clk_txt, sizeof clk_txt, "%.3f", clk);
  const std::string clock_expr = o.clock_ns > 0 ? std::string(clk_txt) : "$ClockNs";
  for (const auto& s : o.hls_steps)
    if (s != "csim" && s != "csynth" && s != "cosim" && s != "export")
      return fail("HLS step '" + s + "' is not one of csim, csynth, cosim, export");
  if (!std::regex_match(o.rtl_top, std::regex("[A-Za-z_][A-Za-z0-9_$]*"))) return fail("RTL top '" + o.rtl_top + "' is not a module name");
  if (!std::regex_match(o.clock_port, std::regex("[A-Za-z_][A-Za-z0-9_]*"))) return fail("clock port '" + o.clock_port + "' is not a port name");

  const MemoryBits mem = memory_bits(*c);
  std::string impl = o.stripe_impl;
  if (impl == "auto") impl = (has_uram(part) && mem.stripe_buffer > (1LL << 20)) ? "uram" : "bram";
  if (impl != "bram" && impl != "uram") return fail("stripe buffer memory '" + o.stripe_impl + "' is not auto, bram or uram");

  std::vector<fs::path> rtl;
  std::string err;
  if (!rtl_sources(src, rtl, err)) return fail(err);

  // what the RTL does not cover
  if (!declares_module(rtl, o.rtl_top))
    r.notes.push_back("module " + o.rtl_top + " is not in the sources of rtl/csgm_top.f: the RTL flows (Vivado, Yosys, Verilator) need --rtl-top MODULE until it exists");
  // the generated support table (gen_params.py ENGINE_LIMITS): the RTL stops at elaboration outside it
  if (!c->rtl_unsupported.empty())
    r.notes.push_back("configuration " + c->name + " is outside the RTL: " + c->rtl_unsupported +
                      "; the RTL flows stop at elaboration, the HLS flow covers it");

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) return fail("cannot create " + o.out_dir + ": " + ec.message());
  const fs::path out = fs::canonical(o.out_dir, ec);
  if (ec) return fail("cannot resolve " + o.out_dir + ": " + ec.message());

  // copied parameter files
  const fs::path out_pkg = out / "csgm_params_pkg.sv";
  struct Copy {
    fs::path from, to;
  };
  for (const Copy& cp : {Copy{pkg, out_pkg}, Copy{tcl, out / "csgm_params.tcl"}, Copy{hpp, out / "include" / "csgm_params.hpp"}}) {
    std::string t;
    if (!read_file(cp.from, t)) return fail("cannot read " + cp.from.string());
    if (!write_file(cp.to, t, err)) return fail(err);
    r.files.push_back(cp.to.string());
  }
  // RTL source list: the package first, then rtl/csgm_top.f in its order
  std::string flist = "// generated by csgm synth for configuration " + c->name +
                      ": the configuration package, then rtl/csgm_top.f (absolute paths)\n" + out_pkg.string() + "\n";
  std::vector<std::string> all_src = {out_pkg.string()}, depth_src = {out_pkg.string()};
  const fs::path depth_ram = out / "yosys" / "csgm_ram_sdp_depth.sv";
  bool ram_replaced = false;
  for (const auto& p : rtl) {
    flist += p.string() + "\n";
    all_src.push_back(p.string());
    if (p.filename() == "csgm_ram_sdp.sv") {
      depth_src.push_back(depth_ram.string());
      ram_replaced = true;
    } else {
      depth_src.push_back(p.string());
    }
  }
  if (!ram_replaced)
    r.notes.push_back("rtl/csgm_top.f has no csgm_ram_sdp.sv: the logic-depth flow maps every memory to flip-flops");
  if (!write_file(out / "rtl" / "csgm_top.f", flist, err)) return fail(err);
  r.files.push_back((out / "rtl" / "csgm_top.f").string());
  fs::create_directories(out / "reports", ec);

  std::string notes;
  for (const auto& n : r.notes) notes += "NOTE: " + n + "\n";
  std::map<std::string, std::string> v = {
      {"HEADER", "generated by csgm synth from scripts/params/csgm_params.toml, configuration " + c->name +
                     "; do not edit (run csgm synth again)"},
      {"CONFIG", c->name},
      {"CAMEL", camel(c->name)},
      {"DESCRIPTION", c->description},
      {"SOURCE_DIR", fs::weakly_canonical(src).string()},
      {"OUT_DIR", out.string()},
      {"PART", part},
      {"PART_EXPR", part_expr},
      {"PART_XC7", params::SynthPartXc7},
      {"CLOCK_NS", clk_txt},
      {"CLOCK_EXPR", clock_expr},
      {"HLS_STEPS", join(o.hls_steps, " ")},
      {"STRIPE_IMPL", impl},
      {"STRIPE_KBIT", std::to_string(mem.stripe_buffer / 1024)},
      {"RTL_TOP", o.rtl_top},
      {"CLOCK_PORT", o.clock_port},
      {"RTL_SOURCES", join(all_src, " ")},
      {"DEPTH_SOURCES", join(depth_src, " ")},
      {"NOTES", notes},
      {"MAX_WIDTH", std::to_string(c->max_width)},
      {"MAX_HEIGHT", std::to_string(c->max_height)},
      {"MAX_DISP", std::to_string(c->max_disp)},
      {"MEMORY", memory_table(*c)},
  };
  struct Out {
    const char* tpl;
    const char* path;
    const char* family;
  };
  const Out outs[] = {
      {"README.txt", "README.txt", ""},
      {"settings.tcl", "settings.tcl", ""},
      {"run_hls.tcl", "hls/run_hls.tcl", ""},
      {"directives.tcl", "hls/directives.tcl", ""},
      {"vivado_synth.tcl", "rtl/vivado_synth.tcl", ""},
      {"csgm_top_ooc.xdc", "rtl/csgm_top_ooc.xdc", ""},
      {"yosys_synth.ys", "yosys/synth_xcup.ys", "xcup"},
      {"yosys_synth.ys", "yosys/synth_xc7.ys", "xc7"},
      {"yosys_logic_depth.ys", "yosys/logic_depth.ys", ""},
      {"csgm_ram_sdp_depth.sv", "yosys/csgm_ram_sdp_depth.sv", ""},
      {"run_yosys.sh", "yosys/run_yosys.sh", ""},
  };
  for (const Out& f : outs) {
    const detail::Template* t = nullptr;
    for (int i = 0; i < detail::kNumTemplates; ++i)
      if (std::string(detail::kTemplates[i].name) == f.tpl) t = &detail::kTemplates[i];
    if (!t) return fail(std::string("template ") + f.tpl + " missing from the build");
    v["FAMILY"] = f.family;
    const std::string text = fill(t->text, v, err);
    if (!err.empty()) return fail(std::string(f.tpl) + ": " + err);
    if (!write_file(out / f.path, text, err)) return fail(err);
    r.files.push_back((out / f.path).string());
  }
  fs::permissions(out / "yosys" / "run_yosys.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  // the Vivado IP packaging of csgm_axi_top (ip_writer.hpp)
  err = write_ip_package({c->name, c->description, fs::weakly_canonical(src).string(), out.string(), out_pkg.string()}, r.files);
  if (!err.empty()) return fail(err);
  return r;
}

}  // namespace csgm::synth
