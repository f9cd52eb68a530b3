// csgm_fault: bin/csgm with a fault switch, built for the tests only (never installed, not in
// bin/csgm).  Before an engine other than the model is compared with the model (run_frame), the
// environment may change its result:
//   CSGM_FAULT_FLIP=X,Y,OUTPUT,BIT   flip bit BIT of output OUTPUT (final | unfilled | conf) at (X, Y)
//   CSGM_FAULT_STAT=NAME=VALUE       set the engine stat NAME (e.g. status_errors=4: a core status bit)
// A malformed value ends the program with exit code 125 and a message, so a test cannot pass on a
// switch that did nothing.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "csgm/sim/builtin_engines.hpp"
#include "csgm/sim/commands.hpp"
#include "csgm/sim/out_dir.hpp"
#include "csgm/sim/verify.hpp"

namespace {

[[noreturn]] void bad(const char* what, const char* v) {
  std::fprintf(stderr, "csgm_fault: malformed %s '%s'\n", what, v);
  std::exit(125);
}

}  // namespace

int main(int argc, char** argv) {
  csgm::sim::install_interrupt_cleanup();
  csgm::register_builtin_engines();
  const char* flip = std::getenv("CSGM_FAULT_FLIP");
  const char* stat = std::getenv("CSGM_FAULT_STAT");
  int fx = -1, fy = -1, fbit = -1;
  char out[16] = {};
  if (flip && (std::sscanf(flip, "%d,%d,%15[a-z],%d", &fx, &fy, out, &fbit) != 4 || fx < 0 || fy < 0 || fbit < 0 ||
               fbit > 15 || (std::strcmp(out, "final") && std::strcmp(out, "unfilled") && std::strcmp(out, "conf"))))
    bad("CSGM_FAULT_FLIP (X,Y,final|unfilled|conf,BIT)", flip);
  std::string sname;
  double sval = 0;
  if (stat) {
    const char* eq = std::strchr(stat, '=');
    char* end = nullptr;
    if (!eq || eq == stat) bad("CSGM_FAULT_STAT (NAME=VALUE)", stat);
    sval = std::strtod(eq + 1, &end);
    if (end == eq + 1 || *end) bad("CSGM_FAULT_STAT (NAME=VALUE)", stat);
    sname.assign(stat, eq);
  }
  if (flip || stat) {
    const std::string which = out;
    csgm::sim::set_engine_result_hook([=](const csgm::Engine&, csgm::FrameResult& r, int width, int height) {
      if (flip) {
        auto& v = which == "final" ? r.disp : which == "unfilled" ? r.unfilled : r.conf;
        if (fx >= width || fy >= height) {
          std::fprintf(stderr, "csgm_fault: CSGM_FAULT_FLIP pixel (%d, %d) is outside the frame\n", fx, fy);
          std::exit(125);
        }
        const size_t i = static_cast<size_t>(fy) * static_cast<size_t>(width) + static_cast<size_t>(fx);
        v[i] = static_cast<uint16_t>(v[i] ^ (1u << fbit));
      }
      if (stat) r.stats[sname] = sval;
    });
  }
  return csgm::sim::run_cli(argc, argv);
}
