// Fuzz target: the configuration parser and the command-line value checks of sim/ and model/
// (csgm::set_value / validate through csgm::sim::resolve_config, the `--config FILE` TOML loader,
// finish_runtime, check_frame_fits, num_disp_for_gt, read_info).
//
// The input is text, one instruction per line (so the corpus stays readable):
//   set:KEY=VALUE          a --set argument, in order
//   config:ARG             --config ARG instead of the TOML text (a name, a path, anything)
//   fit:W H SCALE FW FH    check_frame_fits(resolved configuration, W, H, ..., SCALE, FW, FH)
//   gt:MAX                 num_disp_for_gt(resolved configuration, MAX)
//   any other line         a line of the TOML file given as --config FILE (kept in memory)
// An empty TOML text means --config small.  The same text is also read as a dataset info.txt.
//
// Properties: every call returns or throws csgm::sim::InputError (anything else escapes and
// crashes); a resolved runtime has every value inside its configuration's range; every override
// reads back (get_value) as what was set; finish_runtime accepts exactly the runtimes validate()
// accepts; a frame check that passes means the frame fits; num_disp_for_gt returns a multiple of
// disp_step above MAX and within max_disp.
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "csgm/runtime.hpp"
#include "csgm/sim/config.hpp"
#include "csgm/sim/dataset.hpp"
#include "csgm/sim/io.hpp"
#include "fuzz_common.hpp"

namespace {

using csgm::sim::InputError;

// The TOML text lives in a memory file, named by /proc/self/fd/N (no disk traffic per input).
std::string memory_file(const std::string& text) {
  static int fd = -1;
  if (fd < 0) {
    fd = ::memfd_create("csgm-fuzz-config", 0);
    if (fd < 0) csgm::fuzz::fail("memfd_create failed");
  }
  if (::ftruncate(fd, 0) != 0) csgm::fuzz::fail("ftruncate failed");
  if (!text.empty() && ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    csgm::fuzz::fail("pwrite failed");
  return "/proc/self/fd/" + std::to_string(fd);
}

bool in_range(int v, csgm::IntRange r) { return v >= r.lo && v <= r.hi; }

bool is_bool_key(const std::string& k) {
  const csgm::RuntimeKey* r = csgm::find_runtime_key(k);
  return r && r->bool_field;
}

// The canonical text of a value set_value accepted ("+7" -> "7", "on" -> "true").
std::string canonical(const std::string& key, const std::string& v) {
  if (is_bool_key(key)) return (v == "1" || v == "true" || v == "on" || v == "yes") ? "true" : "false";
  return std::to_string(std::strtol(v.c_str(), nullptr, 10));
}

void check_runtime(const csgm::ConfigInfo& c, const csgm::Runtime& rt) {
  CSGM_FUZZ_CHECK(in_range(rt.num_disp, c.r_num_disp) && rt.num_disp % c.disp_step == 0,
                  "num_disp " + std::to_string(rt.num_disp));
  CSGM_FUZZ_CHECK(in_range(rt.p1, c.r_p1), "p1 " + std::to_string(rt.p1));
  CSGM_FUZZ_CHECK(in_range(rt.p2, c.r_p2), "p2 " + std::to_string(rt.p2));
  CSGM_FUZZ_CHECK(in_range(rt.uniqueness, c.r_uniqueness), "uniqueness " + std::to_string(rt.uniqueness));
  CSGM_FUZZ_CHECK(in_range(rt.lr_tol, c.r_lr_tol), "lr_tol " + std::to_string(rt.lr_tol));
}

void run_one(const std::string& input) {
  std::vector<std::string> sets;
  std::string config_arg, toml;
  bool have_config = false;
  std::vector<std::string> fits, gts;
  std::istringstream is(input);
  for (std::string line; std::getline(is, line);) {
    if (line.rfind("set:", 0) == 0) {
      sets.push_back(line.substr(4));
    } else if (line.rfind("config:", 0) == 0) {
      config_arg = line.substr(7);
      have_config = true;
    } else if (line.rfind("fit:", 0) == 0) {
      fits.push_back(line.substr(4));
    } else if (line.rfind("gt:", 0) == 0) {
      gts.push_back(line.substr(3));
    } else {
      toml += line + "\n";
    }
  }
  // the same text as a dataset info.txt: key=value lines
  try {
    csgm::sim::read_info(memory_file(input));
  } catch (const InputError&) {
  }
  const bool blank = toml.find_first_not_of(" \t\r\n") == std::string::npos;
  if (!have_config) config_arg = blank ? "small" : memory_file(toml);

  csgm::sim::ResolvedConfig rc;
  try {
    rc = csgm::sim::resolve_config(config_arg, sets);
  } catch (const InputError&) {
    return;
  }
  CSGM_FUZZ_CHECK(rc.cfg != nullptr, "resolved without a configuration");
  const csgm::ConfigInfo& c = *rc.cfg;
  check_runtime(c, rc.rt);
  // every override reads back as set (the last one of a key wins)
  for (size_t i = 0; i < rc.overrides.size(); ++i) {
    const auto& [k, v] = rc.overrides[i];
    bool later = false;
    for (size_t j = i + 1; j < rc.overrides.size(); ++j) later = later || rc.overrides[j].first == k;
    if (later) continue;
    CSGM_FUZZ_CHECK(csgm::get_value(rc.rt, k) == canonical(k, v), k + " = '" + v + "' reads back as '" +
                                                                        csgm::get_value(rc.rt, k) + "'");
    csgm::Runtime again = rc.rt;
    CSGM_FUZZ_CHECK(csgm::set_value(c, again, k, csgm::get_value(rc.rt, k)).empty(), "the value read back is refused");
  }
  for (const auto& k : csgm::sim::structural_keys())
    CSGM_FUZZ_CHECK(!csgm::sim::structural_value(c, k).empty(), "structural key " + k + " has no value");
  (void)csgm::sim::runtime_json(rc.rt);
  (void)csgm::sim::config_json(c);

  // finish_runtime agrees with validate
  {
    csgm::Runtime rt = rc.rt;
    rt.width = c.census_w;
    rt.height = c.census_h;
    const bool valid = csgm::validate(c, rt).empty();
    bool finished = true;
    try {
      csgm::sim::finish_runtime(c, rt, c.census_w, c.census_h);
    } catch (const InputError&) {
      finished = false;
    }
    CSGM_FUZZ_CHECK(valid == finished, "finish_runtime and validate disagree");
    if (valid) CSGM_FUZZ_CHECK(rc.rt.p1 <= rc.rt.p2, "p1 > p2 accepted");
  }

  for (const auto& f : fits) {
    std::istringstream fs(f);
    long w = 0, h = 0, fw = 0, fh = 0;
    double scale = 1;
    fs >> w >> h >> scale >> fw >> fh;
    auto clamp_int = [](long v) { return static_cast<int>(std::max<long>(-(1L << 30), std::min<long>(v, 1L << 30))); };
    const int iw = clamp_int(w), ih = clamp_int(h);
    bool fits_ok = true;
    try {
      csgm::sim::check_frame_fits(c, iw, ih, "fuzz", scale, clamp_int(fw), clamp_int(fh));
    } catch (const InputError&) {
      fits_ok = false;
    }
    const bool inside = iw >= c.census_w && ih >= c.census_h && iw <= c.max_width && ih <= c.max_height;
    CSGM_FUZZ_CHECK(fits_ok == inside, "check_frame_fits(" + std::to_string(iw) + "x" + std::to_string(ih) + ")");
    (void)csgm::sim::fitting_config(iw, ih, clamp_int(fw));
  }
  for (const auto& g : gts) {
    char* end = nullptr;
    const double max_gt = std::strtod(g.c_str(), &end);
    if (!std::isfinite(max_gt) || max_gt <= 0) continue;  // info.txt values are finite and positive
    int nd = 0;
    try {
      nd = csgm::sim::num_disp_for_gt(c, max_gt, "fuzz");
    } catch (const InputError&) {
      continue;
    }
    CSGM_FUZZ_CHECK(nd % c.disp_step == 0 && nd >= c.disp_step && nd <= c.max_disp && nd > max_gt,
                    "num_disp_for_gt(" + g + ") = " + std::to_string(nd));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  run_one(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
