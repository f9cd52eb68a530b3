// Options several subcommands of csgm share, and the shared steps of eval and compare
// (cmd_options.hpp).
#include "cmd_options.hpp"

#include <iostream>

#include "csgm/runtime.hpp"
#include "csgm/sim/builtin_engines.hpp"

namespace csgm::sim {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

static std::string settable_keys() {
  std::vector<std::string> k;
  for (const auto& key : runtime_keys())
    if (key != "width" && key != "height") k.push_back(key);
  return join(k);
}

void add_pipeline_options(CLI::App* s, PipelineOptions& p) {
  s->add_option("-c,--config", p.config,
                "Configuration: a built one (small, default, d128, ...; `csgm configs` lists them all) or a TOML file "
                "with base = \"NAME\" and runtime values in a [defaults] table")
      ->type_name("NAME|FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str();
  s->add_option("--set", p.sets,
                "Runtime parameter key=value, repeatable, applied after the configuration: " + settable_keys() +
                    " (width/height come from the images)")
      ->type_name("KEY=VALUE");
  s->add_option("--engine", p.engine,
                "Engine: model (streaming C++ model), rtl (Verilated RTL), hls (HLS C simulation); built here: " +
                    join(engine_kinds()))
      ->type_name("KIND")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str();
  s->add_option("--scale", p.scale,
                "Resample the images first (INTER_AREA when shrinking); GT and masks nearest-neighbour, GT disparities "
                "scaled with the width")
      ->type_name("FACTOR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str();
  s->add_flag("-q,--quiet", p.quiet, "No progress messages on stderr (errors and notes still appear)");
  s->add_option("--refine", p.refine,
                "Software refinement after the pipeline (docs/refine.md): plane fit per segment of the left colour "
                "image (color) or of the texture image (texture); the refined map becomes the main output")
      ->type_name("color|texture|off")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str();
  s->add_option("--refine-set", p.refine_sets, "Refinement parameter key=value, repeatable (docs/refine.md lists them)")
      ->type_name("KEY=VALUE");
}

void add_gt_options(CLI::App* s, std::string& gt, double& gt_scale, std::vector<std::string>& masks) {
  s->add_option("--gt", gt,
                "Ground truth: 8/16-bit PNG (disparity = value / scale, 0 unknown) or PFM (+inf or 0 unknown)")
      ->type_name("FILE");
  s->add_option("--gt-scale", gt_scale, "GT scale (default: 256 for a 16-bit PNG = KITTI, 1 for 8-bit PNG and PFM)")
      ->type_name("S")
      ->check(CLI::PositiveNumber);
  s->add_option("--mask", masks, "Evaluation mask (8-bit, 255 = evaluated), repeatable; none = every pixel with GT")
      ->type_name("FILE");
}

void add_sgbm_options(CLI::App* s, SgbmOptions& cv) {
  s->add_option("--cv-mode", cv.mode, "StereoSGBM mode: sgbm, hh (8 paths), 3way, hh4")->capture_default_str();
  s->add_option("--cv-block-size", cv.block_size, "StereoSGBM blockSize (odd)")->capture_default_str();
  s->add_option("--cv-p1", cv.p1, "StereoSGBM P1 (default 8*blockSize^2, grey input)")->type_name("INT");
  s->add_option("--cv-p2", cv.p2, "StereoSGBM P2 (default 32*blockSize^2)")->type_name("INT");
  s->add_option("--cv-disp12-max-diff", cv.disp12_max_diff, "StereoSGBM disp12MaxDiff (LR check; -1 = off)")
      ->capture_default_str();
  s->add_option("--cv-uniqueness", cv.uniqueness, "StereoSGBM uniquenessRatio (%)")->capture_default_str();
  s->add_option("--cv-speckle-window", cv.speckle_window, "StereoSGBM speckleWindowSize (0 = off)")->capture_default_str();
  s->add_option("--cv-speckle-range", cv.speckle_range, "StereoSGBM speckleRange (px)")->capture_default_str();
  s->add_option("--cv-pre-filter-cap", cv.pre_filter_cap, "StereoSGBM preFilterCap (0 = OpenCV default)")
      ->capture_default_str();
  s->add_option("--cv-pad", cv.pad,
                "Left border padding of both images by numDisparities columns before SGBM (cropped afterwards): "
                "replicate, constant (zeros), none")
      ->capture_default_str();
}

std::vector<PlannedPair> plan_pairs(const ResolvedConfig& rc, const std::string& data, const PairSpec& single) {
  if (!data.empty()) return plan_dataset(rc, data, single.scale);
  return {plan_single(rc, single)};
}

std::unique_ptr<StagedDir> open_outputs(const std::string& out, const std::string& json,
                                        const std::vector<PlannedPair>& plan) {
  std::unique_ptr<StagedDir> dir;
  if (!out.empty()) {
    dir = std::make_unique<StagedDir>(out);
    dir->protect(plan_inputs(plan));
  }
  if (!json.empty()) check_writable_file(json, "--json");
  return dir;
}

nlohmann::ordered_json report_head(const std::string& tool, const ResolvedConfig& rc, const Engine& engine) {
  nlohmann::ordered_json j;
  j["tool"] = tool;
  nlohmann::ordered_json cj = config_json(*rc.cfg);
  cj["source"] = rc.source;
  j["config"] = cj;
  j["engine"] = engine.kind();
  return j;
}

void write_report(const nlohmann::ordered_json& j, StagedDir* dir, const std::string& name, const std::string& what,
                  const std::string& json_path) {
  if (dir) {
    dir->write_text(name, j.dump(2) + "\n");
    dir->commit();
    std::cout << what << ": " << dir->out().string() << "\n";
  }
  if (!json_path.empty()) {
    write_file_atomic(json_path, j.dump(2) + "\n");
    std::cout << "report: " << json_path << "\n";
  }
}

}  // namespace csgm::sim
