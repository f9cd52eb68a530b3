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
                "  fill, median            %12lld bits  %10.1f kbit\n"
                "  P2 table                %12lld bits  %10.1f kbit\n"
                "  WTA beats (folded)      %12lld bits  %10.1f kbit\n"
                "  total                   %12lld bits  %10.1f kbit\n"
                "  (whole-frame SGM would store %lld bits, %.1f kbit, instead of the stripe buffer)",
                m.census_lines, kbit(m.census_lines), m.path_lines, kbit(m.path_lines), m.stripe_buffer,
                kbit(m.stripe_buffer), m.reorder, kbit(m.reorder), m.post, kbit(m.post), m.p2_table, kbit(m.p2_table), m.wta_beats, kbit(m.wta_beats), m.total(), kbit(m.total()),
                m.whole_frame_cost_volume, kbit(m.whole_frame_cost_volume));
  return buf;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

// ---- device presets and memory styles -------------------------------------------------------
// The buffers of the [memory] table (gen_params.py MEMORY_BUFFERS), their names in the SV package
// (csgm_params_pkg::Mem*) and in the HLS flags (-DCSGM_HLS_MEM_*), and the style names by id.
constexpr int kNumBuffers = 5;
const char* const kBufferKey[kNumBuffers] = {"census_lines", "path_lines", "stripe", "reorder", "post_lines"};
const char* const kBufferSv[kNumBuffers] = {"MemCensusLines", "MemPathLines", "MemStripe", "MemReorder", "MemPostLines"};
const char* const kBufferHls[kNumBuffers] = {"CENSUS_LINES", "PATH_LINES", "STRIPE", "REORDER", "POST_LINES"};
constexpr int kStripe = 2;
const char* const kStyleName[4] = {"auto", "block", "distributed", "ultra"};
constexpr int kStyleUltra = 3;

struct Device {
  const char* name;
  const char* description;
  const char* part;
  const char* family;
  double clock_ns;
  const char* mem[kNumBuffers];
  const char* resources;  // JSON object: resource -> available
};
#define CSGM_DEVICE_ROW(n, d, p, f, c, m0, m1, m2, m3, m4, r) Device{n, d, p, f, c, {m0, m1, m2, m3, m4}, r},
const Device kDevices[] = {CSGM_FOR_EACH_DEVICE(CSGM_DEVICE_ROW)};
#undef CSGM_DEVICE_ROW

const Device* find_device(const std::string& name) {
  for (const Device& d : kDevices)
    if (name == d.name) return &d;
  return nullptr;
}

int style_id(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kStyleName[i]) return i;
  return -1;
}

/// UltraRAM count of a device's resources ("URAM": N), 0 when absent.
int uram_of(const Device& d) {
  std::smatch m;
  const std::string r = d.resources;
  return std::regex_search(r, m, std::regex("\"URAM\":\\s*(\\d+)")) ? std::stoi(m[1]) : 0;
}

bool has_uram(const std::string& part) {
  for (const Device& d : kDevices)
    if (part == d.part) return uram_of(d) > 0;
  // UltraScale+ parts with UltraRAM: Zynq UltraScale+ ZU4, ZU5, ZU7, ZU11, ZU15, ZU17, ZU19 (not ZU1-3,
  // ZU6, ZU9), Kria K26, Virtex / Kintex UltraScale+ (xcvu*p, xcku*p; a few of them have none)
  std::smatch m;
  if (std::regex_search(part, m, std::regex("^xczu(\\d+)"))) {
    const int n = std::stoi(m[1]);
    return n == 4 || n == 5 || n == 7 || n == 11 || n == 15 || n == 17 || n == 19;
  }
  return part.rfind("xck26", 0) == 0 || std::regex_search(part, std::regex("^xc(vu|ku)\\d+p"));
}

/// The Yosys family of a part: xc7, xcup or ecp5 ("" when unknown).
std::string family_of(const std::string& part) {
  std::string p;
  for (char ch : part) p += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (p.rfind("xc7", 0) == 0) return "xc7";
  if (p.rfind("xczu", 0) == 0 || p.rfind("xck26", 0) == 0 || std::regex_search(p, std::regex("^xc(vu|ku|au)\\d+p")))
    return "xcup";
  if (p.rfind("lfe5", 0) == 0) return "ecp5";
  return "";
}

}  // namespace

std::string device_names() {
  std::string s;
  for (const Device& d : kDevices) s += (s.empty() ? "" : ", ") + std::string(d.name);
  return s;
}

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

  // device preset, part and clock
  const Device* dev = nullptr;
  if (!o.device.empty()) {
    dev = find_device(o.device);
    if (!dev) return fail("no device '" + o.device + "' (known: " + device_names() + ")");
  }
  std::string part_expr, part;
  if (dev && o.part.empty()) {
    part_expr = dev->part;
    part = dev->part;
  } else if (o.part.empty() || o.part == "xcup") {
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
  const double clk = o.clock_ns > 0 ? o.clock_ns : dev ? dev->clock_ns : params::SynthClockNs;
  char clk_txt[32];
  std::snprintf(clk_txt, sizeof clk_txt, "%.3f", clk);
  const std::string clock_expr = (o.clock_ns > 0 || dev) ? std::string(clk_txt) : "$ClockNs";
  for (const auto& s : o.hls_steps)
    if (s != "csim" && s != "csynth" && s != "cosim" && s != "export")
      return fail("HLS step '" + s + "' is not one of csim, csynth, cosim, export");
  if (!std::regex_match(o.rtl_top, std::regex("[A-Za-z_][A-Za-z0-9_$]*"))) return fail("RTL top '" + o.rtl_top + "' is not a module name");
  if (!std::regex_match(o.clock_port, std::regex("[A-Za-z_][A-Za-z0-9_]*"))) return fail("clock port '" + o.clock_port + "' is not a port name");

  const MemoryBits mem = memory_bits(*c);
  if (o.stripe_impl != "auto" && o.stripe_impl != "bram" && o.stripe_impl != "uram")
    return fail("stripe buffer memory '" + o.stripe_impl + "' is not auto, bram or uram");
  // the device's UltraRAM and family, unless --part names another part
  const bool dev_part = dev && part == dev->part;
  const bool uram = dev_part ? uram_of(*dev) > 0 : has_uram(part);
  const std::string family = dev_part ? std::string(dev->family) : !family_of(part).empty() ? family_of(part) : dev ? dev->family : "";

  // memory style of each buffer: --stripe-impl, else the configuration's [memory] style, else the
  // device preset's, else (stripe buffer) UltraRAM on a part that has it when the buffer exceeds
  // 1 Mbit, else auto.  The package's Mem* lines are rewritten with the result.
  std::string pkg_text;
  if (!read_file(pkg, pkg_text)) return fail("cannot read " + pkg.string());
  int style[kNumBuffers];
  std::string style_from[kNumBuffers];
  for (int b = 0; b < kNumBuffers; ++b) {
    std::smatch m;
    if (!std::regex_search(pkg_text, m, std::regex(std::string("localparam int ") + kBufferSv[b] + " = (\\d+);")))
      return fail(pkg.string() + " has no " + kBufferSv[b] + " (rebuild: the generator writes it)");
    style[b] = std::stoi(m[1]);
    if (style[b] < 0 || style[b] > 3) return fail(pkg.string() + ": " + kBufferSv[b] + " = " + m[1].str() + " is not a memory style");
    style_from[b] = "configuration";
    if (style[b] == 0 && dev && style_id(dev->mem[b]) > 0) {
      style[b] = style_id(dev->mem[b]);
      style_from[b] = std::string("device ") + dev->name;
    }
    if (b == kStripe && style[b] == 0 && !dev && uram && mem.stripe_buffer > (1LL << 20)) {
      style[b] = kStyleUltra;
      style_from[b] = "part (UltraRAM, buffer above 1 Mbit)";
    }
    if (b == kStripe && o.stripe_impl != "auto") {
      style[b] = o.stripe_impl == "uram" ? kStyleUltra : 1;
      style_from[b] = "--stripe-impl " + o.stripe_impl;
    }
    if (style[b] == kStyleUltra && !uram)
      return fail(std::string("the ") + kBufferKey[b] + " buffer is to be UltraRAM (" + style_from[b] + ") but part " + part +
                  " has none");
  }
  bool any_ultra = false;
  std::string pkg_noultra = pkg_text;
  std::string hls_mem_flags, mem_lines;
  for (int b = 0; b < kNumBuffers; ++b) {
    const std::regex line(std::string("localparam int ") + kBufferSv[b] + " = \\d+;");
    pkg_text = std::regex_replace(pkg_text, line, std::string("localparam int ") + kBufferSv[b] + " = " + std::to_string(style[b]) + ";");
    pkg_noultra = std::regex_replace(pkg_noultra, line, std::string("localparam int ") + kBufferSv[b] + " = " +
                                                          std::to_string(style[b] == kStyleUltra ? 1 : style[b]) + ";");
    any_ultra = any_ultra || style[b] == kStyleUltra;
    hls_mem_flags += std::string(b ? " " : "") + "-DCSGM_HLS_MEM_" + kBufferHls[b] + "=" + std::to_string(style[b]);
    char line_txt[160];
    std::snprintf(line_txt, sizeof line_txt, "  %-14s %-12s (%s)\n", kBufferKey[b], kStyleName[style[b]], style_from[b].c_str());
    mem_lines += line_txt;
  }
  const std::string impl = style[kStripe] == kStyleUltra ? "uram" : style[kStripe] == 2 ? "lutram" : "bram";
  if (family.empty())
    r.notes.push_back("part " + part + " is of no family the fit flow knows (xc7, xcup, ecp5): yosys/synth_fit.ys uses xcup");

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
    if (cp.from == pkg) t = pkg_text;  // with the memory styles resolved for this part
    if (cp.from == tcl)
      for (int b = 0; b < kNumBuffers; ++b)
        t = std::regex_replace(t, std::regex(std::string("set ") + kBufferSv[b] + " \\w+"),
                               std::string("set ") + kBufferSv[b] + " " + kStyleName[style[b]]);
    if (!write_file(cp.to, t, err)) return fail(err);
    r.files.push_back(cp.to.string());
  }
  // the xc7 comparison run of Yosys cannot map UltraRAM: its package has block RAM there instead
  const fs::path xc7_pkg = out / "yosys" / "csgm_params_pkg_xc7.sv";
  if (any_ultra) {
    if (!write_file(xc7_pkg, pkg_noultra, err)) return fail(err);
    r.files.push_back(xc7_pkg.string());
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

  // the fit flow: the device's family, UltraRAM where the part has it; the resources of the preset
  // (also when --part names a preset's part) for hls/synth/fit_report.py
  const Device* res_dev = dev;
  if (!res_dev)
    for (const Device& d : kDevices)
      if (part == d.part) res_dev = &d;
  const std::string fit_family = family.empty() ? "xcup" : family;
  std::string fit_synth;
  if (fit_family == "ecp5")
    fit_synth = "synth_ecp5 -top " + o.rtl_top;
  else
    fit_synth = "synth_xilinx -family " + fit_family + " -top " + o.rtl_top + " -noiopad -noclkbuf" + (uram ? " -uram" : "");
  if (!res_dev)
    r.notes.push_back("part " + part + " is no device preset (" + device_names() +
                      "): the fit report gives the cells used, without the part's resources");
  {
    auto q = [](const std::string& t) {
      std::string e = "\"";
      for (char ch : t) e += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      return e + "\"";
    };
    std::string j = "{\n  \"generated\": " + q("csgm synth; do not edit") + ",\n  \"config\": " + q(c->name) +
                    ",\n  \"top\": " + q(o.rtl_top) + ",\n  \"device\": " + q(res_dev ? res_dev->name : "") +
                    ",\n  \"description\": " + q(res_dev ? res_dev->description : "") + ",\n  \"part\": " + q(part) +
                    ",\n  \"family\": " + q(fit_family) + ",\n  \"clock_ns\": " + clk_txt + ",\n  \"synth\": " + q(fit_synth) +
                    ",\n  \"resources\": " + (res_dev ? res_dev->resources : "{}") + ",\n  \"memory\": {";
    for (int b = 0; b < kNumBuffers; ++b) j += std::string(b ? ", " : "") + q(kBufferKey[b]) + ": " + q(kStyleName[style[b]]);
    j += "}\n}\n";
    if (!write_file(out / "yosys" / "device.json", j, err)) return fail(err);
    r.files.push_back((out / "yosys" / "device.json").string());
  }
  std::vector<std::string> xc7_src = all_src;
  if (any_ultra) xc7_src[0] = xc7_pkg.string();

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
      {"DEVICE", res_dev ? std::string(res_dev->name) + " (" + res_dev->description + ")" : "none (no device preset)"},
      {"FIT_FAMILY", fit_family},
      {"FIT_SYNTH", fit_synth},
      {"HLS_MEM_FLAGS", hls_mem_flags},
      {"MEMORY_STYLES", mem_lines},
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
      {"yosys_fit.ys", "yosys/synth_fit.ys", ""},
      {"csgm_ram_sdp_depth.sv", "yosys/csgm_ram_sdp_depth.sv", ""},
      {"run_yosys.sh", "yosys/run_yosys.sh", ""},
  };
  for (const Out& f : outs) {
    const detail::Template* t = nullptr;
    for (int i = 0; i < detail::kNumTemplates; ++i)
      if (std::string(detail::kTemplates[i].name) == f.tpl) t = &detail::kTemplates[i];
    if (!t) return fail(std::string("template ") + f.tpl + " missing from the build");
    v["FAMILY"] = f.family;
    v["RTL_SOURCES"] = join(std::string(f.family) == "xc7" ? xc7_src : all_src, " ");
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
