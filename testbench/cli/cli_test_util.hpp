// Helpers for the `csgm` command tests: run the built binary, temporary folders, small pairs.
#pragma once

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "csgm_test_env.hpp"

namespace csgm::test {

namespace fs = std::filesystem;

inline fs::path csgm_binary() { return fs::path(CSGM_BINARY_DIR) / "bin" / "csgm"; }

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct CmdResult {
  int code = -1;
  std::string out, err;
  std::vector<std::string> err_lines() const {
    std::vector<std::string> l;
    std::istringstream is(err);
    for (std::string s; std::getline(is, s);)
      if (!s.empty()) l.push_back(s);
    return l;
  }
};

/// A temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string t = (fs::temp_directory_path() / "csgm-cli-test-XXXXXX").string();
    std::vector<char> b(t.begin(), t.end());
    b.push_back('\0');
    if (!::mkdtemp(b.data())) throw std::runtime_error("mkdtemp failed");
    path_ = b.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& s) const { return path_ / s; }

 private:
  fs::path path_;
};

/// Runs `binary` with the arguments, after the environment assignments `env` ("" or "K=V ...");
/// stdout and stderr captured through files in `tmp`.
inline CmdResult run_binary(const fs::path& binary, const std::vector<std::string>& args, const fs::path& tmp,
                            const std::string& env = "") {
  std::string cmd = (env.empty() ? "" : env + " ") + shell_quote(binary.string());
  for (const auto& a : args) cmd += " " + shell_quote(a);
  const fs::path o = tmp / ".stdout", e = tmp / ".stderr";
  cmd += " >" + shell_quote(o.string()) + " 2>" + shell_quote(e.string()) + " </dev/null";
  const int st = std::system(cmd.c_str());
  CmdResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  r.out = slurp(o);
  r.err = slurp(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

/// Runs bin/csgm with the arguments (run_binary).
inline CmdResult run_csgm(const std::vector<std::string>& args, const fs::path& tmp) {
  return run_binary(csgm_binary(), args, tmp);
}

/// Textured synthetic pair: right = left shifted by `shift` columns (left border replicated).
inline void synthetic_pair(int w, int h, int shift, uint64_t seed, cv::Mat& left, cv::Mat& right) {
  std::mt19937_64 rng(seed);
  cv::Mat noise(h, w + shift, CV_8UC3);
  for (int y = 0; y < noise.rows; ++y)
    for (int x = 0; x < noise.cols; ++x)
      noise.at<cv::Vec3b>(y, x) = cv::Vec3b(uint8_t(rng()), uint8_t(rng()), uint8_t(rng()));
  cv::GaussianBlur(noise, noise, cv::Size(3, 3), 0.8);
  left = noise(cv::Rect(shift, 0, w, h)).clone();
  right = noise(cv::Rect(0, 0, w, h)).clone();
}

/// A small real pair from middlebury2003/<scene>, shrunk by `shrink` (INTER_AREA) and cropped to
/// w x h at (x0, y0); GT (nearest, divided by shrink) written as 8-bit PNG with scale 4*... see below.
struct SmallPair {
  fs::path left, right, gt, nonocc, all, disc;
  double gt_scale = 0;
  double max_gt = 0;
};

/// Writes left.png, right.png, gt.png (8-bit, disparity = value / gt_scale) and the three masks into
/// `dir`.  Returns false if the dataset pair is absent.
inline bool make_small_pair(const std::string& scene, const fs::path& dir, int w, int h, int x0, int y0, int shrink,
                            SmallPair& p) {
  const fs::path src = pair_dir("middlebury2003", scene);
  if (src.empty()) return false;
  const double src_scale = scene == "tsukuba" ? 16 : scene == "venus" ? 8 : 4;
  fs::create_directories(dir);
  auto shrink_img = [&](const cv::Mat& m, int interp) {
    cv::Mat o;
    if (shrink == 1) return m.clone();
    if (interp == cv::INTER_AREA) {
      cv::resize(m, o, cv::Size(m.cols / shrink, m.rows / shrink), 0, 0, cv::INTER_AREA);
    } else {  // nearest: the source pixel under each output centre
      o.create(m.rows / shrink, m.cols / shrink, m.type());
      for (int y = 0; y < o.rows; ++y)
        for (int x = 0; x < o.cols; ++x) o.at<uint8_t>(y, x) = m.at<uint8_t>(y * shrink + shrink / 2, x * shrink + shrink / 2);
    }
    return o;
  };
  const cv::Rect roi(x0, y0, w, h);
  cv::Mat l = shrink_img(cv::imread((src / "left.png").string(), cv::IMREAD_UNCHANGED), cv::INTER_AREA)(roi);
  cv::Mat r = shrink_img(cv::imread((src / "right.png").string(), cv::IMREAD_UNCHANGED), cv::INTER_AREA)(roi);
  // GT: keep the file's integer values (disparity = value / src_scale) and divide the disparity by
  // `shrink` through the scale: value / (src_scale * shrink)
  cv::Mat g = shrink_img(cv::imread((src / "gt.png").string(), cv::IMREAD_GRAYSCALE), cv::INTER_NEAREST)(roi);
  p.left = dir / "left.png";
  p.right = dir / "right.png";
  p.gt = dir / "gt.png";
  cv::imwrite(p.left.string(), l);
  cv::imwrite(p.right.string(), r);
  cv::imwrite(p.gt.string(), g);
  p.gt_scale = src_scale * shrink;
  double mx = 0;
  cv::minMaxLoc(g, nullptr, &mx);
  p.max_gt = mx / p.gt_scale;
  for (const char* m : {"nonocc", "all", "disc"}) {
    cv::Mat k = shrink_img(cv::imread((src / (std::string(m) + ".png")).string(), cv::IMREAD_GRAYSCALE), cv::INTER_NEAREST)(roi);
    const fs::path f = dir / (std::string(m) + ".png");
    cv::imwrite(f.string(), k);
    (std::string(m) == "nonocc" ? p.nonocc : std::string(m) == "all" ? p.all : p.disc) = f;
  }
  return true;
}

/// Reads a PFM written by csgm independently of the library: header, then float rows bottom to top.
inline bool read_pfm_raw(const fs::path& f, int& w, int& h, double& scale, std::vector<float>& rows_top_down,
                         std::string& header) {
  const std::string b = slurp(f);
  size_t pos = 0;
  int nl = 0;
  while (pos < b.size() && nl < 3)
    if (b[pos++] == '\n') ++nl;
  if (nl < 3) return false;
  header = b.substr(0, pos);
  std::istringstream is(header);
  std::string magic;
  is >> magic >> w >> h >> scale;
  if (magic != "Pf" || w <= 0 || h <= 0) return false;
  if (b.size() - pos != size_t(w) * h * 4) return false;
  rows_top_down.assign(size_t(w) * h, 0.f);
  for (int fr = 0; fr < h; ++fr)  // file row fr is image row h-1-fr
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = reinterpret_cast<const unsigned char*>(b.data() + pos + (size_t(fr) * w + x) * 4);
      const uint32_t u = uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
      float v;
      std::memcpy(&v, &u, 4);
      rows_top_down[size_t(h - 1 - fr) * w + x] = v;
    }
  return true;
}

}  // namespace csgm::test
