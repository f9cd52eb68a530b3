// Shared pieces of the subcommands.
#include "csgm/sim/report.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "csgm/sim/io.hpp"

namespace fs = std::filesystem;

namespace csgm::sim {

namespace {
std::atomic<bool> g_quiet{false};
std::mutex g_msg_mutex;
}  // namespace

void set_quiet(bool q) { g_quiet = q; }

void note(const std::string& msg) {
  std::lock_guard<std::mutex> lock(g_msg_mutex);
  std::cerr << "csgm: note: " << msg << std::endl;
}

void progress(const std::string& msg) {
  if (g_quiet) return;
  std::lock_guard<std::mutex> lock(g_msg_mutex);
  std::cerr << "csgm: " << msg << std::endl;
}

void note_verification_summary(const std::string& kind, long failed, long pairs, long words) {
  std::lock_guard<std::mutex> lock(g_msg_mutex);
  std::cerr << "csgm: verification failed: engine '" << kind << "' differs from the model or reported core errors on "
            << failed << " of " << pairs << " pairs (" << words << (words == 1 ? " word differs)" : " words differ)") << std::endl;
}

std::vector<std::pair<std::string, std::string>> name_masks(const std::vector<std::string>& files) {
  std::vector<std::pair<std::string, std::string>> out;
  std::map<std::string, int> seen;
  for (const auto& f : files) {
    std::string n = fs::path(f).stem().string();
    if (n.empty()) n = "mask";
    const int k = ++seen[n];
    if (k > 1) n += "#" + std::to_string(k);
    out.emplace_back(n, f);
  }
  return out;
}

PairInput load_pair(const PairSpec& s) {
  PairInput in;
  in.spec = s;
  const cv::Mat l_raw = load_image(s.left, "left image");
  const cv::Mat r_raw = load_image(s.right, "right image");
  if (l_raw.size() != r_raw.size())
    throw InputError("left image '" + s.left + "' is " + std::to_string(l_raw.cols) + "x" + std::to_string(l_raw.rows) +
                     " but right image '" + s.right + "' is " + std::to_string(r_raw.cols) + "x" + std::to_string(r_raw.rows) +
                     "; a pair must have one size");
  bool rl = false, rr = false;
  cv::Mat l8 = to_8bit(l_raw, "left image '" + s.left + "'", &rl);
  cv::Mat r8 = to_8bit(r_raw, "right image '" + s.right + "'", &rr);
  if (rl) note("left image '" + s.left + "' is 16-bit: reduced to 8 bits by v >> 8 (docs/fixed_point.md s1)");
  if (rr) note("right image '" + s.right + "' is 16-bit: reduced to 8 bits by v >> 8 (docs/fixed_point.md s1)");
  in.reduced16 = rl || rr;
  in.original = l8.size();
  cv::Mat gt;
  if (!s.gt.empty()) {
    gt = load_gt(s.gt, s.gt_scale, &in.gt_how);
    check_same_size(gt, in.original, "ground truth", s.gt, "the left image");
  }
  std::vector<std::pair<std::string, cv::Mat>> masks;
  for (const auto& [name, file] : s.masks) {
    cv::Mat m = load_mask(file, "mask");
    check_same_size(m, in.original, "mask", file, "the left image");
    masks.emplace_back(name, m);
  }
  if (!(s.scale > 0) || !std::isfinite(s.scale)) throw InputError("--scale must be a positive number");
  if (s.scale != 1.0) {
    // checked before anything is resampled: a large factor would allocate (and take) without bound
    int max_w = 0, max_h = 0;
    for (const auto& c : all_configs()) max_w = std::max(max_w, c.max_width), max_h = std::max(max_h, c.max_height);
    const double sw = std::round(in.original.width * s.scale), sh = std::round(in.original.height * s.scale);
    if (sw > max_w || sh > max_h) {
      std::ostringstream os;
      os << "--scale " << s.scale << " makes left image '" << s.left << "' " << sw << "x" << sh << " (from "
         << in.original.width << "x" << in.original.height << "), more than any configuration holds (at most " << max_w
         << "x" << max_h << ")";
      throw InputError(os.str());
    }
    const cv::Size to = scaled_size(in.original, s.scale);
    l8 = resize_image(l8, to);
    r8 = resize_image(r8, to);
    if (!gt.empty()) {
      gt = resample_nearest(gt, to);
      const float f = float(double(to.width) / double(in.original.width));
      gt *= f;  // +inf stays +inf
      in.gt_how += ", scaled by " + std::to_string(f) + " (nearest neighbour)";
    }
    for (auto& [name, m] : masks) m = resample_nearest(m, to);
  }
  in.left8 = l8;
  in.right8 = r8;
  in.left_grey = grey_bt601(l8);
  in.right_grey = grey_bt601(r8);
  in.gt = gt;
  in.masks = std::move(masks);
  return in;
}

GreyPair grey_pair(const PairInput& in) {
  GreyPair p;
  p.width = in.width();
  p.height = in.height();
  p.left.resize(size_t(p.width) * p.height);
  p.right.resize(p.left.size());
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      p.left[size_t(y) * p.width + x] = in.left_grey.at<uint8_t>(y, x);
      p.right[size_t(y) * p.width + x] = in.right_grey.at<uint8_t>(y, x);
    }
  return p;
}

FrameRun run_frame(Engine& e, const GreyPair& pair, const Runtime& rt) {
  FrameRun f;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    f.r = e.run(pair, rt);
  } catch (const std::invalid_argument& ex) {
    throw InputError("engine '" + e.kind() + "' rejected the frame: " + ex.what());
  }
  f.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const size_t n = size_t(pair.width) * pair.height;
  if (f.r.disp.size() != n || f.r.unfilled.size() != n || f.r.conf.size() != n)
    throw std::logic_error("engine '" + e.kind() + "' returned maps of the wrong size");
  if (e.kind() != "model") {
    if (const auto& hook = engine_result_hook()) hook(e, f.r, pair.width, pair.height);
    const auto model = make_model_engine(e.config().name);
    if (!model) throw std::logic_error("no model of configuration '" + e.config().name + "' to check engine '" + e.kind() + "' with");
    const FrameResult m = model->run(pair, rt);
    f.verify = compare_with_model(e.kind(), f.r, m, pair.width, pair.height);
  }
  f.disp = words_to_float(f.r.disp, pair.width, pair.height);
  f.unfilled = words_to_float(f.r.unfilled, pair.width, pair.height);
  return f;
}

void write_frame_files(StagedDir& dir, const std::string& prefix, const FrameRun& f, const Runtime& rt) {
  const int w = rt.width, h = rt.height;
  dir.write(prefix + "disparity.pfm", encode_pfm(f.disp));
  dir.write(prefix + "disparity.png", encode_png(words_to_kitti(f.r.disp, w, h)));
  const auto [lo, hi] = color_range(rt);
  dir.write(prefix + "disparity_color.png", encode_png(color_map(f.disp, lo, hi)));
  dir.write(prefix + "disparity_unfilled.pfm", encode_pfm(f.unfilled));
  dir.write(prefix + "confidence.png", encode_png(bytes_to_mat(f.r.conf, w, h)));
}

void add_frame_json(nlohmann::ordered_json& j, const FrameRun& f) {
  bool stages = false;
  for (int i = 0; i < kNumModelStages; ++i) stages = stages || f.r.stage_ms[i] != 0;
  if (stages || !f.verify.checked) {
    nlohmann::ordered_json st;
    for (int i = 0; i < kNumModelStages; ++i) st[Engine::stage_name(i)] = f.r.stage_ms[i];
    j["stage_ms"] = st;
  }
  j["total_ms"] = f.r.total_ms;
  j["wall_ms"] = f.wall_ms;
  j["invalid_fraction_unfilled"] = invalid_fraction(f.r.unfilled);
  j["invalid_fraction"] = invalid_fraction(f.r.disp);
  j["framing_errors"] = f.r.framing_errors;
  for (const auto& [k, v] : f.r.stats) {
    const std::string key = j.contains(k) ? "engine_" + k : k;
    j[key] = num(v);
  }
  if (f.verify.checked) {
    j[j.contains("mismatches") ? "verification_mismatches" : "mismatches"] = f.verify.mismatches;
    j["verification"] = verification_json(f.verify);
  }
}

std::vector<ScoreRow> score_pair(const std::string& name, const cv::Mat& est, const PairInput& in) {
  std::vector<ScoreRow> rows;
  if (in.gt.empty()) return rows;
  if (in.masks.empty()) {
    rows.push_back({name, "gt", score(est, in.gt)});
  } else {
    for (const auto& [mname, m] : in.masks) rows.push_back({name, mname, score(est, in.gt, m)});
  }
  return rows;
}

nlohmann::ordered_json rows_json(const std::vector<ScoreRow>& rows) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& r : rows) j[r.pair][r.mask] = metrics_json(r.m);
  return j;
}

}  // namespace csgm::sim
