// csgm_refine_eval: a test-only driver that runs the streaming model and the refinement over the
// pairs of one or more dataset folders and scores both (invalid counts as bad).  Used to measure and
// tune docs/refine.md; the user-facing way is `csgm eval --refine ...`.
//
//   csgm_refine_eval --data DIR[@CONFIG] [--data DIR2@CONFIG2 ...] [--config default] [--set key=value ...]
//                    [--refine color|texture|off] [--refine-set key=value ...] [--num-disp N|auto]
//                    [--cache DIR] [--out DIR] [--threads 1]
//
// Each --data folder runs with its own configuration (DIR@CONFIG; without @, --config).  num_disp auto
// (default): the GT maximum (max_gt_disparity of info.txt) rounded up to the next multiple of the
// configuration's disp_step strictly above it, as `csgm eval` does.
//
//   --cache DIR            the pipeline's maps of every pair are stored there once (key: pair folder,
//                          configuration, num_disp, --set) and read back on later runs, so tuning
//                          runs only the refinement
//   --grid "k1=a,b;k2=c"   every combination of refinement values, one line each (means, figures, ms)
//   --loo "k1=a,b;k2=c"    leave-one-out cross-validation over the pairs: every combination is scored
//                          on every pair once; for each pair the combination that is best on the other
//                          pairs (objective below) is scored on it.  Prints the per-pair table (pipeline,
//                          tuned on all, cross-validated) and the means per --data folder.
//   --check                with --loo: fail (exit 1, naming the row) when a row's cross-validated figure
//                          is more than 0.3 above the pipeline's, or a target below is missed;
//                          a --data folder that does not exist: "SKIPPED" and exit 77
//   --target-mean I=V      with --check: the cross-validated mean of --data folder I (0, 1, ...) <= V
//   --target-gain I=V      with --check: ... at least V below the pipeline's mean
//   --figures DIR          docs/figures/refine_*.png of the first pair (half size)
//   --out DIR              per pair: maps, debug images and overview.png (maps / error pictures)
// Objective of --loo (lower is better), over the pairs tuned on: the mean over pairs of the change of
// the pair's mean bad > 1 px against the pipeline, plus 2 x every point by which a row (pair and mask)
// rises more than 0.3 above the pipeline's (the no-regression rule of docs/refine.md).
// Diagnostics on stderr (environment): CSGM_REFINE_DIAG=1 (where the bad pixels are: by class,
// replaced or not, the unobservable left band), CSGM_REFINE_SEGDIAG=1 (the segments that cost most),
// CSGM_REFINE_ORACLE=1 (an upper bound: every doubtful pixel set to the GT; never a result).
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "csgm/engine.hpp"
#include "csgm/refine.hpp"
#include "csgm/runtime.hpp"
#include "refine_test_util.hpp"

namespace fs = std::filesystem;
using namespace csgm;

namespace {

[[noreturn]] void die(const std::string& m) {
  std::cerr << "csgm_refine_eval: " << m << std::endl;
  std::exit(1);
}

struct Row {
  std::string pair, mask;
  test::Score s;
  int pk = 0;  // index of the pair
};

std::string f2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// The pipeline's maps of one pair, stored by --cache: magic, width, height, total_ms, then disp,
// unfilled, conf (uint16 each).  A file that does not match is recomputed.
bool read_cache(const fs::path& f, int w, int h, FrameResult& r) {
  std::ifstream in(f, std::ios::binary);
  if (!in) return false;
  char magic[8] = {};
  int32_t cw = 0, ch = 0;
  double ms = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&cw), 4);
  in.read(reinterpret_cast<char*>(&ch), 4);
  in.read(reinterpret_cast<char*>(&ms), 8);
  if (!in || std::string(magic, 8) != "CSGMHW01" || cw != w || ch != h) return false;
  const size_t n = static_cast<size_t>(w) * h;
  for (auto* v : {&r.disp, &r.unfilled, &r.conf}) {
    v->resize(n);
    in.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(2 * n));
  }
  r.total_ms = ms;
  return static_cast<bool>(in);
}

void write_cache(const fs::path& f, int w, int h, const FrameResult& r) {
  fs::create_directories(f.parent_path());
  const fs::path tmp = f.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary);
    const int32_t cw = w, ch = h;
    o.write("CSGMHW01", 8);
    o.write(reinterpret_cast<const char*>(&cw), 4);
    o.write(reinterpret_cast<const char*>(&ch), 4);
    o.write(reinterpret_cast<const char*>(&r.total_ms), 8);
    for (const auto* v : {&r.disp, &r.unfilled, &r.conf})
      o.write(reinterpret_cast<const char*>(v->data()), static_cast<std::streamsize>(2 * v->size()));
    if (!o) die("cannot write " + tmp.string());
  }
  fs::rename(tmp, f);
}

// Key of the mean-shift image: the parameters it depends on.
std::string ms_key(const refine::Params& p) {
  std::string k;
  for (const char* n : {"segmentation", "ms_spatial", "ms_range", "ms_levels", "texture_window", "texture_gain"})
    k += refine::get_value(p, n) + "/";
  return k;
}

std::vector<std::pair<std::string, std::vector<std::string>>> parse_grid(const std::string& grid) {
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  std::stringstream gs(grid);
  for (std::string part; std::getline(gs, part, ';');) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) die("--grid/--loo needs k=v1,v2;...: " + part);
    std::vector<std::string> vals;
    std::stringstream vs(part.substr(eq + 1));
    for (std::string v; std::getline(vs, v, ',');) vals.push_back(v);
    if (vals.empty()) die("--grid/--loo: no value for " + part.substr(0, eq));
    axes.emplace_back(part.substr(0, eq), vals);
  }
  return axes;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config = "default", mode = "off", out, nd_arg = "auto", cache;
  std::vector<std::string> datas, sets, rsets;
  int threads = 1;
  std::string grid, loo, figures;
  bool check = false;
  std::vector<std::pair<int, double>> target_mean, target_gain;
  auto parse_target = [](const std::string& v) {
    const auto eq = v.find('=');
    if (eq == std::string::npos) die("--target-* needs I=V: " + v);
    return std::make_pair(std::stoi(v.substr(0, eq)), std::stod(v.substr(eq + 1)));
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) die("missing value after " + a);
      return argv[++i];
    };
    if (a == "--data") datas.push_back(val());
    else if (a == "--config") config = val();
    else if (a == "--set") sets.push_back(val());
    else if (a == "--refine") mode = val();
    else if (a == "--refine-set") rsets.push_back(val());
    else if (a == "--num-disp") nd_arg = val();
    else if (a == "--out") out = val();
    else if (a == "--cache") cache = val();
    else if (a == "--threads") threads = std::stoi(val());
    else if (a == "--grid") grid = val();
    else if (a == "--loo") loo = val();
    else if (a == "--figures") figures = val();
    else if (a == "--check") check = true;
    else if (a == "--target-mean") target_mean.push_back(parse_target(val()));
    else if (a == "--target-gain") target_gain.push_back(parse_target(val()));
    else die("unknown option " + a);
  }
  if (datas.empty()) die("--data DIR is required");
  cv::setNumThreads(threads);
  refine::Params rp;
  const bool do_refine = mode != "off";
  if (do_refine) {
    const std::string m = refine::set_value(rp, "segmentation", mode);
    if (!m.empty()) die(m);
  }
  for (const auto& s : rsets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) die("--refine-set needs key=value: " + s);
    const std::string m = refine::set_value(rp, s.substr(0, eq), s.substr(eq + 1));
    if (!m.empty()) die(m);
  }
  if (!loo.empty() && !do_refine) die("--loo needs --refine color|texture");

  struct Loaded {
    std::string name;
    int group = 0;  // index of its --data folder
    test::LoadedPair lp;
    Runtime rt;
    FrameResult hw;
  };
  std::vector<Loaded> pairs;
  std::vector<std::string> group_names;
  double hw_ms = 0;
  std::string set_key;
  for (const auto& s : sets) set_key += "_" + s;
  for (char& c : set_key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
  for (const std::string& spec : datas) {
    const auto at = spec.rfind('@');
    const std::string data = at == std::string::npos ? spec : spec.substr(0, at);
    const std::string cfg_name = at == std::string::npos ? config : spec.substr(at + 1);
    auto engine = make_model_engine(cfg_name);
    if (!engine) die("no configuration " + cfg_name);
    const ConfigInfo& cfg = engine->config();
    std::vector<fs::path> dirs;
    if (!fs::is_directory(data)) {
      if (check) {
        std::cout << "SKIPPED: no dataset folder " << data << std::endl;
        return 77;
      }
      die("no folder " + data);
    }
    for (const auto& e : fs::recursive_directory_iterator(data))
      if (e.is_regular_file() && e.path().filename() == "info.txt") dirs.push_back(e.path().parent_path());
    std::sort(dirs.begin(), dirs.end());
    if (dirs.empty()) die("no pair (info.txt) below " + data);
    group_names.push_back(fs::path(data).filename().string() + "@" + cfg_name);
    for (const auto& dir : dirs) {
      Loaded L;
      L.name = dir.filename().string();
      L.group = static_cast<int>(group_names.size()) - 1;
      std::string err;
      if (!test::load_dataset_pair(dir, L.lp, err)) die(err);
      Runtime& rt = L.rt;
      rt = cfg.defaults;
      rt.width = L.lp.pair.width;
      rt.height = L.lp.pair.height;
      rt.num_disp = nd_arg == "auto" ? test::num_disp_for(cfg, L.lp.max_gt) : std::stoi(nd_arg);
      for (const auto& s : sets) {
        const auto eq = s.find('=');
        if (eq == std::string::npos) die("--set needs key=value: " + s);
        const std::string m = set_value(cfg, rt, s.substr(0, eq), s.substr(eq + 1));
        if (!m.empty()) die(m);
      }
      const std::string v = validate(cfg, rt);
      if (!v.empty()) die(dir.string() + ": " + v);
      const fs::path cf = cache.empty() ? fs::path()
                                        : fs::path(cache) / (dir.parent_path().filename().string() + "_" + L.name + "_" +
                                                             cfg_name + "_d" + std::to_string(rt.num_disp) + set_key + ".bin");
      if (cache.empty() || !read_cache(cf, rt.width, rt.height, L.hw)) {
        L.hw = engine->run(L.lp.pair, rt);
        if (!cache.empty()) write_cache(cf, rt.width, rt.height, L.hw);
      }
      hw_ms += L.hw.total_ms;
      pairs.push_back(std::move(L));
    }
  }
  // mean-shift images per pair, reused while the parameters they depend on do not change
  // (the time of the mean shift is kept with it and counted in every frame's refinement time)
  struct MsEntry {
    std::string key;
    cv::Mat img;
    double ms = 0;
  };
  std::vector<MsEntry> ms_cache(pairs.size());
  auto filtered_of = [&](size_t k, const refine::Params& q) -> const MsEntry& {
    const std::string key = ms_key(q);
    if (ms_cache[k].key != key || ms_cache[k].img.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      ms_cache[k].img = refine::mean_shift_image(pairs[k].lp.left_bgr, q);
      ms_cache[k].ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ms_cache[k].key = key;
    }
    return ms_cache[k];
  };

  // one evaluation of every pair with refinement parameters q (or none); rows and refine time
  auto evaluate = [&](const refine::Params* q, bool verbose, double& rf_ms, const std::string& out_dir) {
    std::vector<Row> rows;
    rf_ms = 0;
    for (size_t pk = 0; pk < pairs.size(); ++pk) {
      const Loaded& L = pairs[pk];
      const Runtime& rt = L.rt;
      std::vector<uint16_t> words = L.hw.disp;
      refine::Result rr;
      if (q) {
        const MsEntry& filt = filtered_of(pk, *q);
        rr = refine::refine(L.lp.left_bgr, L.hw, rt.num_disp, *q, &filt.img);
        rr.stats.ms_segment = filt.ms;  // the time of a frame includes its mean shift
        rr.stats.ms_total += filt.ms;
        words = rr.disp;
        rf_ms += rr.stats.ms_total;
        if (std::getenv("CSGM_REFINE_ORACLE")) {  // upper bound: every doubtful pixel perfect
          for (size_t i = 0; i < words.size(); ++i) {
            const float g = L.lp.gt.at<float>(static_cast<int>(i / rt.width), static_cast<int>(i % rt.width));
            if (rr.doubtful.data[i] && g > 0) words[i] = static_cast<uint16_t>(std::lround(g * 16));
          }
        }
      }
      if (verbose) {
        std::ostringstream msg;
        msg << L.name << " " << rt.width << "x" << rt.height << " D=" << rt.num_disp << " hw " << f2(L.hw.total_ms) << " ms";
        if (q)
          msg << ", refine " << f2(rr.stats.ms_total) << " ms (texture " << f2(rr.stats.ms_texture) << ", mean shift "
              << f2(rr.stats.ms_segment) << ", regions " << f2(rr.stats.ms_regions) << ", fit+replace " << f2(rr.stats.ms_fit) << "), segments " << rr.stats.segments
              << ", planes " << rr.stats.planes << ", doubtful " << rr.stats.doubtful << ", replaced " << rr.stats.replaced;
        std::cerr << msg.str() << std::endl;
        if (q && std::getenv("CSGM_REFINE_DIAG")) {
          // replaced pixels with GT, by reason: invalid / not confident / untextured only; good->bad, bad->good
          long gb[3] = {}, bg[3] = {}, bb[3] = {}, gg[3] = {};
          for (int y = 0; y < rt.height; ++y)
            for (int x = 0; x < rt.width; ++x) {
              const size_t i = static_cast<size_t>(y) * rt.width + x;
              const float g = L.lp.gt.at<float>(y, x);
              if (!(g > 0) || !rr.replaced.data[i]) continue;
              const int why = (L.hw.unfilled[i] == refine::kInvalid || L.hw.disp[i] == refine::kInvalid) ? 0
                              : L.hw.conf[i] < q->conf_threshold                                     ? 1
                                                                                                     : 2;
              const bool b0 = L.hw.disp[i] == refine::kInvalid || std::abs(L.hw.disp[i] / 16.0 - g) > 1;
              const bool b1 = std::abs(words[i] / 16.0 - g) > 1;
              (b0 ? (b1 ? bb : bg) : (b1 ? gb : gg))[why]++;
            }
          // hardware pixels with GT by class: invalid, or conf bucket; counts total / bad
          const int edges[] = {0, 80, 100, 120, 140, 170, 200, 256};
          long tot[8] = {}, bad[8] = {};
          for (int y = 0; y < rt.height; ++y)
            for (int x = 0; x < rt.width; ++x) {
              const size_t i = static_cast<size_t>(y) * rt.width + x;
              const float g = L.lp.gt.at<float>(y, x);
              if (!(g > 0)) continue;
              int c = 0;
              if (L.hw.unfilled[i] != refine::kInvalid)
                for (c = 1; c < 7 && L.hw.conf[i] >= edges[c]; ++c) {}
              ++tot[c];
              bad[c] += L.hw.disp[i] == refine::kInvalid || std::abs(L.hw.disp[i] / 16.0 - g) > 1;
            }
          std::cerr << "    hw classes (total/bad): invalid " << tot[0] << "/" << bad[0];
          for (int c = 1; c < 8; ++c) std::cerr << ", conf<" << edges[c] << " " << tot[c] << "/" << bad[c];
          std::cerr << "\n";
          {
            long why[9] = {};  // invalid pixels with GT not replaced: by segment status (0..6), 7 = plane out of range
            for (int y = 0; y < rt.height; ++y)
              for (int x = 0; x < rt.width; ++x) {
                const size_t i = static_cast<size_t>(y) * rt.width + x;
                if (!(L.lp.gt.at<float>(y, x) > 0) || L.hw.unfilled[i] != refine::kInvalid || rr.replaced.data[i]) continue;
                const int l = rr.labels.at<int>(y, x);
                const int st = static_cast<int>(rr.fits[l].status);
                why[st == 0 ? 7 : st]++;
              }
            std::cerr << "    invalid not replaced:";
            for (int k = 1; k < 8; ++k)
              std::cerr << " " << (k < 7 ? refine::fit_status_name(static_cast<refine::FitStatus>(k)) : "out_of_range") << " "
                        << why[k];
            std::cerr << "\n";
          }
          {
            long c[2][2] = {}, ndb = 0, ndb_bad = 0;  // doubtful: [replaced][bad after]; not doubtful: total, bad
            for (int y = 0; y < rt.height; ++y)
              for (int x = 0; x < rt.width; ++x) {
                const size_t i = static_cast<size_t>(y) * rt.width + x;
                const float g = L.lp.gt.at<float>(y, x);
                if (!(g > 0)) continue;
                const bool bad = words[i] == refine::kInvalid || std::abs(words[i] / 16.0 - g) > 1;
                if (rr.doubtful.data[i]) c[rr.replaced.data[i] ? 1 : 0][bad]++;
                else ++ndb, ndb_bad += bad;
              }
            std::cerr << "    doubtful not replaced good/bad " << c[0][0] << "/" << c[0][1] << ", replaced good/bad " << c[1][0]
                      << "/" << c[1][1] << "; trusted good/bad " << ndb - ndb_bad << "/" << ndb_bad << "\n";
          }
          {
            long band_bad = 0, band_n = 0, bad_all = 0, hw_band_bad = 0;
            for (int y = 0; y < rt.height; ++y)
              for (int x = 0; x < rt.width; ++x) {
                const size_t i = static_cast<size_t>(y) * rt.width + x;
                const float g = L.lp.gt.at<float>(y, x);
                if (!(g > 0)) continue;
                const bool bad = words[i] == refine::kInvalid || std::abs(words[i] / 16.0 - g) > 1;
                const bool hbad = L.hw.disp[i] == refine::kInvalid || std::abs(L.hw.disp[i] / 16.0 - g) > 1;
                bad_all += bad;
                if (x < g) band_n++, band_bad += bad, hw_band_bad += hbad;
              }
            {
              long hb[2] = {}, rb[2] = {}, nn[2] = {};
              for (int y = 0; y < rt.height; ++y)
                for (int x = 0; x < rt.width; ++x) {
                  const size_t i = static_cast<size_t>(y) * rt.width + x;
                  const float g = L.lp.gt.at<float>(y, x);
                  if (!(g > 0)) continue;
                  const int b = x < g;
                  ++nn[b];
                  hb[b] += L.hw.disp[i] == refine::kInvalid || std::abs(L.hw.disp[i] / 16.0 - g) > 1;
                  rb[b] += words[i] == refine::kInvalid || std::abs(words[i] / 16.0 - g) > 1;
                }
              const double tot = double(nn[0] + nn[1]);
              std::cerr << "    % of pixels with GT: visible bad hw " << f2(100 * hb[0] / tot) << " refined " << f2(100 * rb[0] / tot)
                        << "; band (x < gt) " << f2(100 * nn[1] / tot) << "% bad hw " << f2(100 * hb[1] / tot) << " refined "
                        << f2(100 * rb[1] / tot) << "\n";
            }
            std::cerr << "    unobservable band (x < gt): " << band_n << " pixels, bad hw " << hw_band_bad << " refined "
                      << band_bad << " of all bad " << bad_all << "\n";
          }
          if (std::getenv("CSGM_REFINE_SEGDIAG")) {
            std::map<int, std::array<long, 4>> per;  // label -> replaced good->bad, bad->good, size, doubtful
            for (int y = 0; y < rt.height; ++y)
              for (int x = 0; x < rt.width; ++x) {
                const size_t i = static_cast<size_t>(y) * rt.width + x;
                const int l = rr.labels.at<int>(y, x);
                auto& e = per[l];
                ++e[2];
                e[3] += rr.doubtful.data[i] != 0;
                const float g = L.lp.gt.at<float>(y, x);
                if (!(g > 0) || !rr.replaced.data[i]) continue;
                const bool b0 = L.hw.disp[i] == refine::kInvalid || std::abs(L.hw.disp[i] / 16.0 - g) > 1;
                const bool b1 = std::abs(words[i] / 16.0 - g) > 1;
                if (!b0 && b1) ++e[0];
                if (b0 && !b1) ++e[1];
              }
            std::vector<std::pair<long, int>> worst;
            for (auto& [l, e] : per) worst.emplace_back(e[1] - e[0], l);
            std::sort(worst.begin(), worst.end());
            for (size_t k = 0; k < std::min<size_t>(6, worst.size()); ++k) {
              const int l = worst[k].second;
              const auto& fr = rr.fits[l];
              std::cerr << "    segment " << l << ": net " << worst[k].first << " (g->b " << per[l][0] << ", b->g " << per[l][1]
                        << "), size " << per[l][2] << ", doubtful " << per[l][3] << ", support " << fr.support << ", inliers "
                        << fr.inliers << ", plane " << fr.plane.a << " " << fr.plane.b << " " << fr.plane.c << ", box x "
                        << fr.x0 << ".." << fr.x1 << " y " << fr.y0 << ".." << fr.y1 << "\n";
            }
          }
          const char* nm[3] = {"invalid", "lowconf", "untextured"};
          for (int k = 0; k < 3; ++k)
            std::cerr << "    " << nm[k] << ": good->good " << gg[k] << " good->bad " << gb[k] << " bad->good " << bg[k]
                      << " bad->bad " << bb[k] << "\n";
        }
      }
      if (L.lp.masks.empty()) {
        rows.push_back({L.name, "gt", test::score(words, L.lp.gt, cv::Mat()), static_cast<int>(pk)});
      } else {
        for (const auto& [mn, m] : L.lp.masks) rows.push_back({L.name, mn, test::score(words, L.lp.gt, m), static_cast<int>(pk)});
      }
      if (!out_dir.empty()) {
        const fs::path o = fs::path(out_dir) / L.name;
        fs::create_directories(o);
        cv::imwrite((o / "disparity.png").string(), test::words_to_vis(words, rt.width, rt.height, rt.num_disp));
        cv::imwrite((o / "hw_disparity.png").string(), test::words_to_vis(L.hw.disp, rt.width, rt.height, rt.num_disp));
        if (q) {
          cv::imwrite((o / "confidence.png").string(), rr.confidence);
          cv::imwrite((o / "texture.png").string(), rr.texture);
          cv::imwrite((o / "segments.png").string(), refine::label_picture(rr.labels));
          cv::imwrite((o / "replaced.png").string(), rr.replaced);
          cv::imwrite((o / "doubtful.png").string(), rr.doubtful);
          // overview: hardware | refined | segments / doubtful | replaced | texture
          auto c3 = [](const cv::Mat& m) {
            cv::Mat r;
            if (m.channels() == 1) cv::cvtColor(m, r, cv::COLOR_GRAY2BGR);
            else r = m;
            return r;
          };
          cv::Mat top, bot, all;
          cv::hconcat(std::vector<cv::Mat>{test::words_to_vis(L.hw.disp, rt.width, rt.height, rt.num_disp),
                                           test::words_to_vis(words, rt.width, rt.height, rt.num_disp),
                                           refine::label_picture(rr.labels)}, top);
          auto err = [&](const std::vector<uint16_t>& wv) {
            cv::Mat e(rt.height, rt.width, CV_8UC3);
            for (int y = 0; y < rt.height; ++y)
              for (int x = 0; x < rt.width; ++x) {
                const size_t i = static_cast<size_t>(y) * rt.width + x;
                const float g = L.lp.gt.at<float>(y, x);
                const bool bad = wv[i] == refine::kInvalid || std::abs(wv[i] / 16.0 - g) > 1;
                e.at<cv::Vec3b>(y, x) = !(g > 0) ? cv::Vec3b(0, 0, 0) : bad ? cv::Vec3b(0, 0, 255) : cv::Vec3b(128, 128, 128);
              }
            return e;
          };
          cv::hconcat(std::vector<cv::Mat>{err(L.hw.disp), err(words), c3(rr.replaced)}, bot);
          cv::vconcat(top, bot, all);
          cv::imwrite((o / "overview.png").string(), all);
        }
      }
    }
    return rows;
  };

  const size_t ng = group_names.size();
  // mean bad > 1 px of the rows of every --data folder
  auto group_means = [&](const std::vector<Row>& rows) {
    std::vector<double> sum(ng, 0);
    std::vector<int> cnt(ng, 0);
    for (const Row& r : rows) sum[pairs[r.pk].group] += r.s.bad1(), ++cnt[pairs[r.pk].group];
    for (size_t g = 0; g < ng; ++g) sum[g] = cnt[g] ? sum[g] / cnt[g] : 0;
    return sum;
  };
  // every combination of a grid, in order
  auto combinations = [&](const std::string& spec) {
    const auto axes = parse_grid(spec);
    std::vector<std::pair<std::string, refine::Params>> out;
    std::vector<size_t> idx(axes.size(), 0);
    for (;;) {
      refine::Params q = rp;
      std::string label;
      for (size_t a = 0; a < axes.size(); ++a) {
        const std::string m = refine::set_value(q, axes[a].first, axes[a].second[idx[a]]);
        if (!m.empty()) die(m);
        label += (label.empty() ? "" : " ") + axes[a].first + "=" + axes[a].second[idx[a]];
      }
      const std::string bad = refine::validate(q);
      if (!bad.empty()) die(label + ": " + bad);
      out.emplace_back(label, q);
      size_t a = 0;
      for (; a < axes.size(); ++a) {
        if (++idx[a] < axes[a].second.size()) break;
        idx[a] = 0;
      }
      if (a == axes.size()) break;
    }
    return out;
  };

  if (!grid.empty()) {
    // --grid "k1=a,b;k2=c,d": every combination, one line each: mean bad1 per --data folder, mean
    // bad1 and bad0.5 of all rows, then every row's figure at 1 px in row order
    for (const auto& [label, q] : combinations(grid)) {
      double rf = 0;
      const auto rows = evaluate(&q, false, rf, "");
      double s05 = 0, s1 = 0;
      std::string fig;
      for (const Row& r : rows) s05 += r.s.bad05(), s1 += r.s.bad1(), fig += " " + f2(r.s.bad1());
      std::string gm;
      const auto m = group_means(rows);
      for (size_t g = 0; g < ng; ++g) gm += " " + f2(m[g]);
      std::printf("%s | means%s | bad1 %.3f bad0.5 %.3f |%s | %.0f ms\n", label.c_str(), gm.c_str(), s1 / rows.size(),
                  s05 / rows.size(), fig.c_str(), rf / pairs.size());
      std::fflush(stdout);
    }
    return 0;
  }

  if (!loo.empty()) {
    // leave-one-out cross-validation: score every combination on every pair once, then choose per
    // held-out pair on the others
    double rf0 = 0;
    const std::vector<Row> hw_rows = evaluate(nullptr, false, rf0, "");
    const auto combos = combinations(loo);
    std::vector<std::vector<Row>> rows_of(combos.size());
    std::vector<double> ms_of(combos.size());
    for (size_t c = 0; c < combos.size(); ++c) {
      double rf = 0;
      rows_of[c] = evaluate(&combos[c].second, false, rf, "");
      ms_of[c] = rf / pairs.size();
      const auto m = group_means(rows_of[c]);
      std::string gm;
      for (size_t g = 0; g < ng; ++g) gm += " " + f2(m[g]);
      std::fprintf(stderr, "[%zu/%zu] %s | means%s | %.0f ms\n", c + 1, combos.size(), combos[c].first.c_str(), gm.c_str(),
                   ms_of[c]);
    }
    // objective over a set of pairs (excluded: -1 = none)
    auto objective = [&](size_t c, int excluded) {
      const size_t np = pairs.size();
      std::vector<double> d(np, 0);
      std::vector<int> cnt(np, 0);
      double penalty = 0;
      for (size_t r = 0; r < hw_rows.size(); ++r) {
        const int pk = hw_rows[r].pk;
        if (pk == excluded) continue;
        const double delta = rows_of[c][r].s.bad1() - hw_rows[r].s.bad1();
        d[pk] += delta, ++cnt[pk];
        penalty += std::max(0.0, delta - 0.3);
      }
      double sum = 0;
      int n = 0;
      for (size_t pk = 0; pk < np; ++pk)
        if (cnt[pk]) sum += d[pk] / cnt[pk], ++n;
      return (n ? sum / n : 0) + 2 * penalty;
    };
    size_t best_all = 0;
    for (size_t c = 1; c < combos.size(); ++c)
      if (objective(c, -1) < objective(best_all, -1)) best_all = c;
    std::vector<size_t> chosen(pairs.size());
    for (size_t pk = 0; pk < pairs.size(); ++pk) {
      size_t b = 0;
      for (size_t c = 1; c < combos.size(); ++c)
        if (objective(c, static_cast<int>(pk)) < objective(b, static_cast<int>(pk))) b = c;
      chosen[pk] = b;
    }
    std::printf("tuned on all %zu pairs: %s (objective %.3f)\n", pairs.size(), combos[best_all].first.c_str(),
                objective(best_all, -1));
    std::printf("%-10s %-7s %8s %8s %8s %8s %8s  %s\n", "pair", "mask", "pipeline", "all", "chg", "cv", "chg", "chosen without the pair");
    std::vector<Row> cv_rows = hw_rows;
    double worst = -1e9;
    for (size_t r = 0; r < hw_rows.size(); ++r) {
      const int pk = hw_rows[r].pk;
      cv_rows[r] = rows_of[chosen[pk]][r];
      const double h = hw_rows[r].s.bad1(), a = rows_of[best_all][r].s.bad1(), c = cv_rows[r].s.bad1();
      worst = std::max(worst, c - h);
      std::printf("%-10s %-7s %8.2f %8.2f %+8.2f %8.2f %+8.2f  %s\n", hw_rows[r].pair.c_str(), hw_rows[r].mask.c_str(), h, a,
                  a - h, c, c - h, combos[chosen[pk]].first.c_str());
    }
    const auto mh = group_means(hw_rows), ma = group_means(rows_of[best_all]), mc = group_means(cv_rows);
    for (size_t g = 0; g < ng; ++g)
      std::printf("mean %-24s pipeline %.2f  tuned on all %.2f  cross-validated %.2f\n", group_names[g].c_str(), mh[g], ma[g],
                  mc[g]);
    std::printf("largest rise of a row (cross-validated): %+.2f\n", worst);
    int failed = 0;
    if (check) {
      for (size_t r = 0; r < hw_rows.size(); ++r)
        if (cv_rows[r].s.bad1() > hw_rows[r].s.bad1() + 0.3) {
          std::printf("FAIL: %s %s: cross-validated %.2f is more than 0.3 above the pipeline's %.2f\n", hw_rows[r].pair.c_str(),
                      hw_rows[r].mask.c_str(), cv_rows[r].s.bad1(), hw_rows[r].s.bad1());
          ++failed;
        }
      for (const auto& [g, v] : target_mean) {
        if (g < 0 || g >= static_cast<int>(ng)) die("--target-mean: no --data folder " + std::to_string(g));
        if (mc[g] > v) std::printf("FAIL: %s: cross-validated mean %.2f above the target %.2f\n", group_names[g].c_str(), mc[g], v), ++failed;
      }
      for (const auto& [g, v] : target_gain) {
        if (g < 0 || g >= static_cast<int>(ng)) die("--target-gain: no --data folder " + std::to_string(g));
        if (mh[g] - mc[g] < v)
          std::printf("FAIL: %s: cross-validated mean %.2f is less than %.2f below the pipeline's %.2f\n", group_names[g].c_str(),
                      mc[g], v, mh[g]), ++failed;
      }
      std::printf("%s\n", failed ? "check FAILED" : "check passed");
    }
    double cv_ms = 0;
    for (size_t pk = 0; pk < pairs.size(); ++pk) cv_ms += ms_of[chosen[pk]];
    std::printf("time per frame (mean): pipeline model %.1f ms, refinement %.1f ms (tuned on all), %.1f ms (cv choices)\n",
                hw_ms / pairs.size(), ms_of[best_all], cv_ms / pairs.size());
    return failed ? 1 : 0;
  }

  if (!figures.empty()) {
    // docs/figures/refine_*.png: the first pair at half size
    if (!do_refine) die("--figures needs --refine color|texture");
    const Loaded& L = pairs.front();
    const Runtime& rt = L.rt;
    const refine::Result rr = refine::refine(L.lp.left_bgr, L.hw, rt.num_disp, rp);
    auto half = [](const cv::Mat& m, int interp) {
      cv::Mat o;
      cv::resize(m, o, cv::Size(), 0.5, 0.5, interp);
      return o;
    };
    const fs::path d(figures);
    fs::create_directories(d);
    auto put = [&](const char* name, const cv::Mat& m, int interp) {
      cv::imwrite((d / name).string(), half(m, interp), {cv::IMWRITE_PNG_COMPRESSION, 9});
    };
    put("refine_confidence.png", rr.confidence, cv::INTER_AREA);
    put("refine_texture.png", rr.texture, cv::INTER_AREA);
    put("refine_segments.png", refine::label_picture(rr.labels), cv::INTER_NEAREST);
    put("refine_replaced.png", rr.replaced, cv::INTER_NEAREST);
    put("refine_disparity_hw.png", test::words_to_vis(L.hw.disp, rt.width, rt.height, rt.num_disp), cv::INTER_NEAREST);
    put("refine_disparity.png", test::words_to_vis(rr.disp, rt.width, rt.height, rt.num_disp), cv::INTER_NEAREST);
    std::cerr << "figures of " << L.name << " written to " << figures << std::endl;
    return 0;
  }

  double rf_ms = 0;
  const std::vector<Row> rows = evaluate(do_refine ? &rp : nullptr, true, rf_ms, out);
  std::printf("%-10s %-7s %8s %8s %8s\n", "pair", "mask", "pixels", "bad0.5", "bad1");
  double s05 = 0, s1 = 0;
  std::map<std::string, std::pair<double, int>> by_mask;
  for (const Row& r : rows) {
    std::printf("%-10s %-7s %8lld %8.2f %8.2f\n", r.pair.c_str(), r.mask.c_str(), r.s.n, r.s.bad05(), r.s.bad1());
    s05 += r.s.bad05(), s1 += r.s.bad1();
  }
  std::printf("mean of %zu: bad0.5 %.2f  bad1 %.2f\n", rows.size(), s05 / rows.size(), s1 / rows.size());
  if (ng > 1) {
    const auto m = group_means(rows);
    for (size_t g = 0; g < ng; ++g) std::printf("mean bad1 of %s: %.2f\n", group_names[g].c_str(), m[g]);
  }
  std::printf("time per frame (mean): pipeline model %.1f ms, refinement %.1f ms\n", hw_ms / pairs.size(),
              rf_ms / pairs.size());
  return 0;
}
