// The command line of `csgm` (CLI11): a dispatcher.  Each subcommand registers its own options
// and run (add_<name> in cmd_<name>.cpp; `synth` comes from hls/synth).
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include <iostream>
#include <memory>
#include <vector>

#include "cmd_options.hpp"
#include "csgm/sim/commands.hpp"
#include "csgm/sim/report.hpp"
#if defined(CSGM_HAVE_SYNTH)
#include "synth_cli.hpp"  // `csgm synth` (hls/synth, target csgm_synth_cli)
#endif

#ifndef CSGM_VERSION
#define CSGM_VERSION "unknown"
#endif

namespace csgm::sim {

int run_cli(int argc, char** argv) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  cv::setNumThreads(1);  // timing runs are single-threaded; the pre/post-processing is small

  CLI::App app{"census-sgm: census transform + stripe semi-global matching, bit-exact model of the FPGA core", "csgm"};
  app.set_version_flag("--version", std::string("csgm ") + CSGM_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 1 bad input or parameters (message on stderr, nothing written to --out), 2 usage "
      "(unknown option, malformed option value), 3 internal error.  See docs/cli.md.");

  std::vector<Subcommand> subs = {add_run(app), add_eval(app), add_compare(app), add_configs(app)};
#if defined(CSGM_HAVE_SYNTH)
  auto synth_cmd = std::make_shared<csgm::synth::SynthCommand>(app);
  subs.push_back({app.get_subcommand("synth"), [synth_cmd] { return synth_cmd->run(); }});
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string msg = e.what();
    for (auto& c : msg)
      if (c == '\n') c = ' ';
    std::string sub;
    for (const CLI::App* s : app.get_subcommands()) sub = s->get_name();
    std::cerr << "csgm: usage error: " << msg << " (see csgm " << (sub.empty() ? "" : sub + " ") << "--help)" << std::endl;
    return kExitUsage;
  }
  for (const Subcommand& s : subs)
    if (s.app->parsed()) return s.run();
  return kExitUsage;
}

}  // namespace csgm::sim
