// csgm run: one pair through an engine, every output file of the frame and run.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cmd_options.hpp"
#include "csgm/sim/commands.hpp"
#include "csgm/sim/config.hpp"
#include "csgm/sim/io.hpp"
#include "csgm/sim/refine_step.hpp"
#include "csgm/sim/report.hpp"
#include "plan.hpp"

namespace csgm::sim {

namespace {

nlohmann::ordered_json memory_json(const ConfigInfo& c, const Runtime& rt) {
  const MemoryBits m = memory_bits(c, rt.width, rt.num_disp, rt.height);
  nlohmann::ordered_json j;
  j["census_lines"] = m.census_lines;
  j["path_lines"] = m.path_lines;
  j["stripe_buffer"] = m.stripe_buffer;
  j["reorder"] = m.reorder;
  j["post"] = m.post;
  j["p2_table"] = m.p2_table;
  j["wta_beats"] = m.wta_beats;
  j["total"] = m.total();
  j["whole_frame_cost_volume"] = m.whole_frame_cost_volume;
  return j;
}

}  // namespace

int cmd_run(const RunOptions& o) {
  try {
    set_quiet(o.p.quiet);
    const ResolvedConfig rc = resolve_config(o.p.config, o.p.sets);
    auto engine = open_engine(o.p.engine, *rc.cfg);
    if (!(o.error_threshold > 0)) throw InputError("--error-threshold must be positive");
    const RefineSetup rs = resolve_refine(o.p.refine, o.p.refine_sets);
    const PairSpec spec = pair_of_options(o);
    if (o.gt.empty() && (!o.masks.empty() || o.gt_scale > 0)) throw InputError("--mask and --gt-scale need --gt");
    PlannedPair p = plan_single(rc, spec);
    const Runtime& rt = p.rt;
    StagedDir dir(o.out);
    {
      std::vector<std::string> inputs = {o.left, o.right, o.gt};
      inputs.insert(inputs.end(), o.masks.begin(), o.masks.end());
      dir.protect(inputs);
      dir.check_targets({"disparity.pfm", "disparity.png", "disparity_color.png", "disparity_unfilled.pfm", "confidence.png",
                         "run.json", "error.png", "left.png", "right.png", "gt.png", "disparity_refined.pfm",
                         "disparity_refined.png", "disparity_hw.pfm", "disparity_hw.png", "disparity_hw_color.png",
                         "texture.png", "segments.png", "replaced.png"});
    }

    if (!o.trace.empty()) {
      check_writable_file(o.trace, "--trace");
      if (!engine->set_trace(o.trace))
        throw InputError("--trace needs --engine rtl (engine '" + engine->kind() + "' writes no waveform)");
    }
    if (!o.stalls.empty()) {
      double idle = -1, bp = -1;
      char comma = 0, extra = 0;
      std::istringstream is(o.stalls);
      if (!(is >> idle >> comma >> bp) || comma != ',' || (is >> extra) || !(idle >= 0 && idle < 1) || !(bp >= 0 && bp < 1))
        throw InputError("--stalls '" + o.stalls + "' is not IDLE,BACKPRESSURE with both in [0, 1), e.g. 0.2,0.3");
      if (!engine->set_stalls(idle, bp))
        throw InputError("--stalls needs --engine rtl (engine '" + engine->kind() + "' is not a cycle simulation)");
    }
    int shown = 0;
    engine->set_progress([&shown](double done) {
      const int tenth = static_cast<int>(done * 10);
      if (tenth > shown && tenth < 10) {
        shown = tenth;
        progress("  " + std::to_string(10 * tenth) + "% of the frame out");
      }
    });
    progress("running engine '" + engine->kind() + "', configuration '" + rc.cfg->name + "', " + std::to_string(rt.width) +
             "x" + std::to_string(rt.height) + ", num_disp " + std::to_string(rt.num_disp) + " ...");
    FrameRun f = run_frame(*engine, grey_pair(p.in), rt);
    {
      std::ostringstream os;
      os.precision(1);
      os << std::fixed << "frame done in " << f.r.total_ms << (engine->kind() == "rtl" ? " ms (RTL simulation)" : " ms (pipeline)") << ", invalid " << 100 * invalid_fraction(f.r.unfilled)
         << "% before fill, " << 100 * invalid_fraction(f.r.disp) << "% after";
      progress(os.str());
    }
    const RefineRun rr = refine_frame(rs, p.in, rt, f);  // with --refine, f now holds the refined map
    if (rr.on) {
      std::ostringstream os;
      os.precision(1);
      os << std::fixed << "refinement (" << refine::segmentation_name(rs.params.segmentation) << ") done in " << rr.ms
         << " ms: " << rr.result.stats.replaced << " of " << rr.result.stats.doubtful << " doubtful pixels replaced";
      progress(os.str());
    }
    write_frame_files(dir, "", f, rt);
    write_refine_files(dir, "", rr, rt);

    nlohmann::ordered_json j;
    j["tool"] = "csgm run";
    nlohmann::ordered_json cj = config_json(*rc.cfg);
    cj["source"] = rc.source;
    j["config"] = cj;
    j["runtime"] = runtime_json(rt);
    nlohmann::ordered_json ov = nlohmann::ordered_json::object();
    for (const auto& [k, v] : rc.overrides) ov[k] = v;
    j["overrides"] = ov;
    nlohmann::ordered_json im;
    im["width"] = rt.width;
    im["height"] = rt.height;
    im["left"] = o.left;
    im["right"] = o.right;
    im["file_width"] = p.in.original.width;
    im["file_height"] = p.in.original.height;
    im["scale"] = o.p.scale;
    im["reduced_from_16bit"] = p.in.reduced16;
    j["image"] = im;
    j["engine"] = engine->kind();
    add_frame_json(j, f);
    if (rs.on) j["refine"] = refine_json(rs, rr);
    const auto [lo, hi] = color_range(rt);
    j["color_range"] = {lo, hi};
    j["memory_bits"] = memory_json(*rc.cfg, rt);

    if (o.p.scale != 1.0) {
      dir.write("left.png", encode_png(p.in.left8));
      dir.write("right.png", encode_png(p.in.right8));
      if (!p.in.gt.empty()) dir.write("gt.png", encode_png(gt_to_kitti(p.in.gt)));
    }
    std::vector<ScoreRow> rows;
    if (!p.in.gt.empty()) {
      rows = score_pair(std::filesystem::path(o.left).stem().string(), f.disp, p.in);
      const cv::Mat first_mask = p.in.masks.empty() ? cv::Mat() : p.in.masks.front().second;
      dir.write("error.png", encode_png(error_picture(p.in.left_grey, f.disp, p.in.gt, o.error_threshold, first_mask)));
      nlohmann::ordered_json g;
      g["file"] = o.gt;
      g["decoding"] = p.in.gt_how;
      g["error_threshold"] = o.error_threshold;
      if (o.p.scale != 1.0) g["scaled_file"] = "gt.png (16-bit, disparity * 256, 0 unknown)";
      j["gt"] = g;
      nlohmann::ordered_json m;
      for (const auto& r : rows) m[r.mask] = metrics_json(r.m);
      j["metrics"] = m;
    }
    dir.write_text("run.json", j.dump(2) + "\n");
    dir.commit();

    const std::string out = dir.out().string();
    std::cout << "csgm run: " << rt.width << "x" << rt.height << ", configuration '" << rc.cfg->name << "', engine '"
              << engine->kind() << "', num_disp " << rt.num_disp << ", " << std::fixed;
    std::cout.precision(1);
    std::cout << f.r.total_ms << " ms";
    if (rr.on) std::cout << " + refinement " << rr.ms << " ms";
    std::cout << "\n";
    if (!rows.empty()) std::cout << format_table(rows);
    std::cout << "  disparity:   " << out << "/disparity.pfm, " << out << "/disparity.png (KITTI 16-bit)\n"
              << "  colour:      " << out << "/disparity_color.png (0.." << std::lround(hi) << " px, invalid black)\n"
              << (rows.empty() ? "" : "  error:       " + out + "/error.png (bad red, invalid blue, unknown GT black)\n")
              << (rr.on ? "  refinement:  disparity.* is the refined map (= disparity_refined.*), disparity_hw.* the "
                          "pipeline's; confidence.png, texture.png, segments.png, replaced.png\n"
                        : "")
              << "  report:      " << out << "/run.json\n";
    if (!f.verify.ok()) {
      report_verification(f.verify, "");
      std::cerr << "csgm: verification failed: results kept in " << out << " (run.json \"verification\")" << std::endl;
      return kExitMismatch;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    return report_error(e);
  }
}

Subcommand add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one stereo pair through the pipeline and write the maps and run.json");
  run->add_option("-l,--left", o->left, "Left (reference) image: PNG/JPEG/..., 8 or 16 bit, grey or colour")
      ->type_name("FILE")
      ->required();
  run->add_option("-r,--right", o->right, "Right image, same size as the left")->type_name("FILE")->required();
  run->add_option("-o,--out", o->out,
                  "Output folder (created; written only when the run succeeded): disparity.pfm, disparity.png, "
                  "disparity_color.png, disparity_unfilled.pfm, confidence.png, run.json [, error.png, left/right/gt.png "
                  "with --scale]")
      ->type_name("DIR")
      ->required();
  add_pipeline_options(run, o->p);
  add_gt_options(run, o->gt, o->gt_scale, o->masks);
  run->add_option("--error-threshold", o->error_threshold, "Error picture: bad means |d - gt| above this (px)")
      ->capture_default_str();
  run->add_option("--trace", o->trace,
                  "Waveform of the run (engine rtl): an FST file, written as the simulation goes (view with gtkwave)")
      ->type_name("FILE.fst");
  run->add_option("--stalls", o->stalls,
                  "Random stalls (engine rtl): probability of an idle input cycle and of output backpressure per cycle, "
                  "each in [0, 1), e.g. 0.2,0.3")
      ->type_name("IDLE,BACKPRESSURE");
  return {run, [o] { return cmd_run(*o); }};
}

}  // namespace csgm::sim
