// Suite HlsEngine: the csgm engine "hls" (the HLS top in C simulation, hls/engine) against the
// model engine, frame by frame: final map, unfilled map and confidence equal, AXI4-Stream sideband
// right, on random pairs of several configurations (state reused across frames of changing size)
// and on a real pair.  Label hls.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "csgm/engine.hpp"
#include "csgm_test_env.hpp"
#include "hls_engine.hpp"

namespace csgm::test {
namespace {

GreyPair random_pair(int w, int h, int max_disp, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> u8(0, 255), noise(-4, 4), dsel(0, max_disp - 1);
  const int ew = w + 2 * max_disp + 8, g = 4;
  const int gw = ew / g + 2, gh = h / g + 2;
  std::vector<int> grid(static_cast<size_t>(gw) * gh);
  for (auto& v : grid) v = u8(rng);
  auto tex = [&](int x, int y) {
    const int gx = x / g, gy = y / g, fx = x % g, fy = y % g;
    return ((grid[gy * gw + gx] * (g - fx) + grid[gy * gw + gx + 1] * fx) * (g - fy) +
            (grid[(gy + 1) * gw + gx] * (g - fx) + grid[(gy + 1) * gw + gx + 1] * fx) * fy) /
           (g * g);
  };
  const int bs = 10;
  std::vector<int> disp(static_cast<size_t>((w / bs + 1) * (h / bs + 1)));
  for (auto& v : disp) v = dsel(rng);
  auto c8 = [](int v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); };
  GreyPair p;
  p.width = w;
  p.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      p.left.push_back(c8(tex(x + max_disp, y) + noise(rng)));
      p.right.push_back(c8(tex(x + max_disp + disp[(y / bs) * (w / bs + 1) + x / bs], y) + noise(rng)));
    }
  return p;
}

Runtime defaults_for(const Engine& e, int w, int h) {
  Runtime rt = e.config().defaults;
  rt.width = w;
  rt.height = h;
  return rt;
}

std::string first_diff(const char* what, const std::vector<uint16_t>& a, const std::vector<uint16_t>& b, int w) {
  if (a.size() != b.size()) return std::string(what) + ": sizes differ";
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i])
      return std::string(what) + ": first mismatch at x=" + std::to_string(i % w) + " y=" + std::to_string(i / w) +
             ": hls=" + std::to_string(a[i]) + " model=" + std::to_string(b[i]);
  return "";
}

void expect_equal(Engine& hls, Engine& model, const GreyPair& p, const Runtime& rt, const std::string& what) {
  const FrameResult h = hls.run(p, rt);
  const FrameResult m = model.run(p, rt);
  EXPECT_EQ(first_diff("final map", h.disp, m.disp, p.width), "") << what;
  EXPECT_EQ(first_diff("unfilled map", h.unfilled, m.unfilled, p.width), "") << what;
  EXPECT_EQ(first_diff("confidence", h.conf, m.conf, p.width), "") << what;
  ASSERT_TRUE(h.stats.count("out_sideband_errors")) << what;
  EXPECT_EQ(h.stats.at("out_sideband_errors"), 0) << what;
  EXPECT_EQ(m.framing_errors, 0) << what;
}

}  // namespace

TEST(HlsEngine, RegisteredAsHls) {
  register_hls_engine();
  const auto kinds = engine_kinds();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "hls"), kinds.end());
  auto e = make_engine("hls", "small");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), "hls");
  EXPECT_EQ(e->config().name, "small");
  EXPECT_FALSE(make_engine("hls", "no_such_config"));
}

// Where ap_int.h was found the engine runs the HLS top under the vendor's types (csgm::vendor::,
// hls/CMakeLists.txt), which the frame statistics report.
TEST(HlsEngine, BuiltWithVendorTypes) {
#if CSGM_HLS_ENGINE_VENDOR
  auto e = make_hls_engine("small");
  ASSERT_TRUE(e);
  std::mt19937_64 rng(3);
  const GreyPair p = random_pair(24, 12, 16, rng);
  const FrameResult r = e->run(p, defaults_for(*e, 24, 12));
  ASSERT_EQ(r.stats.count("vendor_types"), 1u);
  EXPECT_EQ(r.stats.at("vendor_types"), 1.0);
#else
  GTEST_SKIP() << "no ap_int.h in this build: the hls engine uses native types";
#endif
}

TEST(HlsEngine, RejectsInvalidRuntime) {
  auto e = make_hls_engine("small");
  ASSERT_TRUE(e);
  std::mt19937_64 rng(1);
  const GreyPair p = random_pair(40, 20, 16, rng);
  Runtime rt = defaults_for(*e, 40, 20);
  rt.p1 = rt.p2 + 1;  // P1 <= P2 is required
  EXPECT_THROW(e->run(p, rt), std::invalid_argument);
  rt = defaults_for(*e, 41, 20);  // size differs from the images
  EXPECT_THROW(e->run(p, rt), std::invalid_argument);
}

// Random frames of changing sizes through one engine per configuration, each frame with random
// runtime values: the small configuration, 4 paths, stripe overlap (the sequential schedule), an
// odd stripe height, a centre-symmetric census and the SAD cost (sad5x5).
TEST(HlsEngine, EqualsModelOnRandomFrames) {
  const uint64_t s = seed();
  int ran = 0;
  for (const char* cfg : {"small", "t_p4", "t_ovl", "t_odd", "t_cs", "sad5x5"}) {
    auto hls = make_hls_engine(cfg);
    auto model = make_model_engine(cfg);
    if (!hls || !model) {  // left out of this build (CSGM_HLS_ENGINE_CONFIGS / CSGM_MODEL_CONFIGS)
      std::cout << "[ skipped  ] " << cfg << ": not built in this build" << std::endl;
      continue;
    }
    ++ran;
    const ConfigInfo& c = model->config();
    std::mt19937_64 rng(s ^ std::hash<std::string>()(cfg));
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    for (int f = 0; f < 4; ++f) {
      // frames of at most 96 x 72 (sad5x5 is a 640 x 480 configuration)
      const int w = uni(c.r_width.lo + 4, std::min(c.max_width, 96)), h = uni(c.r_height.lo, std::min(c.max_height, 72));
      const GreyPair p = random_pair(w, h, c.max_disp, rng);
      Runtime rt = defaults_for(*model, w, h);
      rt.num_disp = c.disp_step * uni((c.r_num_disp.lo + c.disp_step - 1) / c.disp_step, c.max_disp / c.disp_step);
      rt.p2 = uni(0, c.p2_max);
      rt.p1 = uni(0, rt.p2);
      rt.p2_adaptive = uni(0, 1);
      rt.uniqueness = uni(0, 1) ? 0 : uni(1, 40);
      rt.lr_check = uni(0, 1);
      rt.lr_tol = uni(0, 2);
      rt.subpixel = uni(0, 1);
      rt.median = uni(0, 1);
      rt.fill = uni(0, 1);
      expect_equal(*hls, *model, p, rt,
                   std::string(cfg) + " frame " + std::to_string(f) + " " + std::to_string(w) + "x" +
                       std::to_string(h) + " (CSGM_SEED=" + std::to_string(s) + ")");
    }
  }
  if (ran == 0) GTEST_SKIP() << "none of the configurations is built for both the hls and the model engine";
}

// Teddy, configuration default at its own size (450 x 375), the defaults.
TEST(HlsEngine, EqualsModelOnRealPair) {
  CSGM_REQUIRE_PAIR(dir, "middlebury2003", "teddy");
  cv::Mat l = cv::imread((dir / "left.png").string(), cv::IMREAD_GRAYSCALE);
  cv::Mat r = cv::imread((dir / "right.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(l.empty() || r.empty());
  GreyPair p;
  p.width = l.cols;
  p.height = l.rows;
  p.left.assign(l.begin<uint8_t>(), l.end<uint8_t>());
  p.right.assign(r.begin<uint8_t>(), r.end<uint8_t>());
  CSGM_ENGINE_OR_SKIP(hls, make_hls_engine, "default");
  CSGM_ENGINE_OR_SKIP(model, make_model_engine, "default");
  expect_equal(*hls, *model, p, defaults_for(*model, p.width, p.height), "teddy default");
}

}  // namespace csgm::test
