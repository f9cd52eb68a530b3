// --refine for run / eval / compare: see csgm/sim/refine_step.hpp and docs/refine.md.
#include "csgm/sim/refine_step.hpp"

#include <opencv2/imgproc.hpp>

#include <chrono>

#include "csgm/sim/eval.hpp"
#include "csgm/sim/io.hpp"

namespace csgm::sim {

RefineSetup resolve_refine(const std::string& mode, const std::vector<std::string>& sets) {
  RefineSetup s;
  if (mode == "off") {
    s.on = false;
  } else if (mode == "color" || mode == "colour" || mode == "texture") {
    s.on = true;
    refine::set_value(s.params, "segmentation", mode);
  } else {
    throw InputError("--refine '" + mode + "' is not valid: must be color, texture or off");
  }
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--refine-set '" + kv + "' must be KEY=VALUE");
    const std::string m = refine::set_value(s.params, kv.substr(0, eq), kv.substr(eq + 1));
    if (!m.empty()) throw InputError("--refine-set: " + m);
  }
  if (!sets.empty() && !s.on) throw InputError("--refine-set needs --refine color or --refine texture");
  return s;
}

RefineRun refine_frame(const RefineSetup& s, const PairInput& in, const Runtime& rt, FrameRun& f) {
  RefineRun r;
  if (!s.on) return r;
  r.on = true;
  cv::Mat left = in.left8;
  if (left.channels() == 4) cv::cvtColor(left, left, cv::COLOR_BGRA2BGR);
  if (left.channels() == 2) left = in.left_grey;
  if (left.channels() == 1) left = in.left_grey;  // docs/fixed_point.md s1 grey either way
  const auto t0 = std::chrono::steady_clock::now();
  r.result = refine::refine(left, f.r, rt.num_disp, s.params);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.hw_disp = f.r.disp;
  r.hw_float = f.disp;
  f.r.disp = r.result.disp;
  f.disp = words_to_float(f.r.disp, rt.width, rt.height);
  return r;
}

void write_refine_files(StagedDir& dir, const std::string& prefix, const RefineRun& r, const Runtime& rt) {
  if (!r.on) return;
  const int w = rt.width, h = rt.height;
  const cv::Mat refined = words_to_float(r.result.disp, w, h);
  dir.write(prefix + "disparity_refined.pfm", encode_pfm(refined));
  dir.write(prefix + "disparity_refined.png", encode_png(words_to_kitti(r.result.disp, w, h)));
  dir.write(prefix + "disparity_hw.pfm", encode_pfm(r.hw_float));
  dir.write(prefix + "disparity_hw.png", encode_png(words_to_kitti(r.hw_disp, w, h)));
  const auto [lo, hi] = color_range(rt);
  dir.write(prefix + "disparity_hw_color.png", encode_png(color_map(r.hw_float, lo, hi)));
  dir.write(prefix + "texture.png", encode_png(r.result.texture));
  dir.write(prefix + "segments.png", encode_png(refine::label_picture(r.result.labels)));
  dir.write(prefix + "replaced.png", encode_png(r.result.replaced));
}

nlohmann::ordered_json refine_json(const RefineSetup& s, const RefineRun& r) {
  if (!s.on) return nullptr;
  nlohmann::ordered_json j;
  j["segmentation"] = refine::segmentation_name(s.params.segmentation);
  nlohmann::ordered_json pj;
  for (const auto& k : refine::param_keys()) pj[k] = refine::get_value(s.params, k);
  j["params"] = pj;
  if (!r.on) return j;
  const refine::Stats& st = r.result.stats;
  j["ms"] = r.ms;
  j["ms_texture"] = st.ms_texture;
  j["ms_segment"] = st.ms_segment;
  j["ms_regions"] = st.ms_regions;
  j["ms_fit"] = st.ms_fit;
  j["segments"] = st.segments;
  j["planes"] = st.planes;
  j["doubtful_pixels"] = st.doubtful;
  j["replaced_pixels"] = st.replaced;
  j["conf_threshold_frame"] = st.conf_threshold;
  j["split_segments"] = st.split_segments;
  j["local_rejected_pixels"] = st.local_rejected;
  nlohmann::ordered_json fs;
  for (int k = 0; k < 7; ++k) fs[refine::fit_status_name(static_cast<refine::FitStatus>(k))] = st.fit_status[k];
  j["segment_status"] = fs;
  j["invalid_fraction_hw"] = invalid_fraction(r.hw_disp);
  return j;
}

}  // namespace csgm::sim
