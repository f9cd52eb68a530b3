// The pieces every subcommand of csgm is made of (private to sim/src): the Subcommand each
// add_<name>(app) returns, the options several subcommands share, and the shared steps of the
// pair-running commands (eval, compare): their pair plan, their output folder and report tail.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "csgm/engine.hpp"
#include "csgm/sim/commands.hpp"
#include "csgm/sim/config.hpp"
#include "csgm/sim/out_dir.hpp"
#include "csgm/sim/report.hpp"
#include "plan.hpp"

namespace csgm::sim {

/// One subcommand: registered with its options by add_<name>(app) (cmd_<name>.cpp); run() is
/// called by the dispatcher (app.cpp) when the command line selected it.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Subcommand add_run(CLI::App& app);
Subcommand add_eval(CLI::App& app);
Subcommand add_compare(CLI::App& app);
Subcommand add_configs(CLI::App& app);

// ---- options shared by several subcommands (cmd_options.cpp)
std::string join(const std::vector<std::string>& v);
/// --config, --set, --engine, --scale, --quiet, --refine, --refine-set
void add_pipeline_options(CLI::App* s, PipelineOptions& p);
/// --gt, --gt-scale, --mask
void add_gt_options(CLI::App* s, std::string& gt, double& gt_scale, std::vector<std::string>& masks);
/// --cv-* (the OpenCV StereoSGBM peer)
void add_sgbm_options(CLI::App* s, SgbmOptions& cv);

// ---- the shared steps of eval and compare (cmd_options.cpp)
/// The pair of the pair mode (--left, --right, --gt, --gt-scale, --mask, --scale) of run, eval
/// and compare, named after its left image.
template <class O>
PairSpec pair_of_options(const O& o) {
  PairSpec s;
  s.name = s.left = o.left;
  s.right = o.right;
  s.gt = o.gt;
  s.gt_scale = o.gt_scale;
  s.masks = name_masks(o.masks);
  s.scale = o.p.scale;
  return s;
}
/// The pairs to run: every pair below `data` (dataset mode) or the pair of `single` (pair mode).
std::vector<PlannedPair> plan_pairs(const ResolvedConfig& rc, const std::string& data, const PairSpec& single);
/// The staged output folder (nullptr without --out; inputs protected) and the --json file checked,
/// both before anything runs.
std::unique_ptr<StagedDir> open_outputs(const std::string& out, const std::string& json,
                                        const std::vector<PlannedPair>& plan);
/// The head of a report: tool, config (with its source), engine.
nlohmann::ordered_json report_head(const std::string& tool, const ResolvedConfig& rc, const Engine& engine);
/// The report into the folder (as `name`, then the folder committed, `what` printed with its path)
/// and into --json.
void write_report(const nlohmann::ordered_json& j, StagedDir* dir, const std::string& name, const std::string& what,
                  const std::string& json_path);

/// The verification summary of a run over pairs (rtl and hls engines) into j, the exit code.
template <class R>
void add_verification_summary(nlohmann::ordered_json& j, const std::vector<R>& res, const std::string& kind) {
  if (kind != "model")
    j["verification"] = verification_summary_json(res, [](const R& r) -> const Verification& { return r.frame.verify; });
}
template <class R>
int exit_code(const std::vector<R>& res, const std::string& kind) {
  return verification_exit(res, [](const R& r) -> const Verification& { return r.frame.verify; }, kind);
}

}  // namespace csgm::sim
