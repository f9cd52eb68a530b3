// Stage `refine` (docs/refine.md): the robust plane fit, the texture map, the segmentation, which
// pixels the refinement may change, the support limits, parameter validation and the gain on a real
// Middlebury pair.  Random tests take their seed from csgm::test::seed() (CSGM_SEED).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "csgm/engine.hpp"
#include "csgm/refine.hpp"
#include "csgm/runtime.hpp"
#include "csgm_test_env.hpp"
#include "refine_test_util.hpp"

namespace csgm::test {
namespace {

using refine::FitStatus;

// ---- plane fit --------------------------------------------------------------------------------

struct Points {
  std::vector<float> x, y, d;
};

// n points of d = a x + b y + c on a w x h image with uniform noise +-noise, and a fraction of outliers
// uniform over [0, 64).
Points plane_points(std::mt19937_64& g, int n, double a, double b, double c, double noise, double outliers, int w = 200,
                    int h = 150) {
  std::uniform_real_distribution<double> ux(0, w - 1), uy(0, h - 1), un(-noise, noise), ud(0, 64), u01(0, 1);
  Points p;
  for (int i = 0; i < n; ++i) {
    const double x = std::round(ux(g)), y = std::round(uy(g));
    const double d = u01(g) < outliers ? ud(g) : a * x + b * y + c + un(g);
    p.x.push_back(static_cast<float>(x));
    p.y.push_back(static_cast<float>(y));
    p.d.push_back(static_cast<float>(d));
  }
  return p;
}

TEST(RefinePlaneFit, RecoversSlantedPlaneWithOutliers) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  refine::Params p;
  p.inlier_threshold = 0.75;
  p.min_inlier_ratio = 0.5;  // 30% outliers: the acceptance limit is not what this test is about
  for (int trial = 0; trial < 20; ++trial) {
    std::uniform_real_distribution<double> ua(-0.3, 0.3), uc(10, 40);
    const double a = ua(g), b = ua(g) / 2, c = uc(g);
    const Points pts = plane_points(g, 600, a, b, c, 0.2, 0.3);
    const refine::FitResult fr = refine::fit_plane(pts.x, pts.y, pts.d, p, static_cast<uint32_t>(s + trial));
    ASSERT_EQ(fr.status, FitStatus::Ok) << refine::fit_status_name(fr.status) << " trial " << trial << " (CSGM_SEED=" << s << ")";
    // the plane itself, everywhere on the image: within 0.1 px of the truth
    for (double x : {0.0, 199.0})
      for (double y : {0.0, 149.0})
        EXPECT_NEAR(fr.plane.at(x, y), a * x + b * y + c, 0.1)
            << "at (" << x << ", " << y << "), trial " << trial << " (CSGM_SEED=" << s << ")";
    // about 70% of the points are on the plane, and every one of them is within the inlier band
    EXPECT_GE(fr.inliers, 0.6 * 600);
    EXPECT_LE(fr.inliers, 0.8 * 600);
    EXPECT_LE(fr.rms, 0.2);
  }
}

TEST(RefinePlaneFit, SameSeedSamePlane) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  const Points pts = plane_points(g, 300, 0.1, -0.05, 25, 0.3, 0.4);
  refine::Params p;
  const auto a = refine::fit_plane(pts.x, pts.y, pts.d, p, 7), b = refine::fit_plane(pts.x, pts.y, pts.d, p, 7);
  EXPECT_EQ(a.plane.a, b.plane.a);
  EXPECT_EQ(a.plane.b, b.plane.b);
  EXPECT_EQ(a.plane.c, b.plane.c);
  EXPECT_EQ(a.inliers, b.inliers);
}

TEST(RefinePlaneFit, SlantBeyondLimitIsRejected) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  refine::Params p;
  p.max_slant = 0.5;
  const Points pts = plane_points(g, 200, 0.8, 0.0, 5, 0.1, 0.0, 60, 60);
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::TooSlanted);
  p.max_slant = 1.0;
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::Ok);
}

TEST(RefinePlaneFit, CollinearPointsAreDegenerate) {
  refine::Params p;
  Points pts;
  for (int i = 0; i < 100; ++i) pts.x.push_back(float(i)), pts.y.push_back(10.0f), pts.d.push_back(20.0f + 0.1f * i);
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::Degenerate);
}

TEST(RefinePlaneFit, ScatterWithoutPlaneHasTooFewInliers) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  refine::Params p;
  const Points pts = plane_points(g, 300, 0, 0, 0, 0, 1.0);  // all outliers
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::TooFewInliers);
}

TEST(RefinePlaneFit, ResidualLimit) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  refine::Params p;
  p.inlier_threshold = 2.0;
  p.max_residual = 0.3;
  const Points pts = plane_points(g, 300, 0.05, 0.05, 20, 1.5, 0.0);  // noisy plane: RMS about 0.87
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::ResidualTooLarge);
  p.max_residual = 1.2;
  EXPECT_EQ(refine::fit_plane(pts.x, pts.y, pts.d, p, 1).status, FitStatus::Ok);
}

// ---- texture, segmentation ----------------------------------------------------------------------

TEST(RefineTexture, WindowedStdDevByHand) {
  const uint64_t s = seed();
  std::mt19937_64 g(s);
  std::uniform_int_distribution<int> u(0, 255);
  cv::Mat grey(9, 11, CV_8UC1);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) grey.at<uint8_t>(y, x) = static_cast<uint8_t>(u(g));
  const cv::Mat t = refine::texture_map(grey, 5);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      double s1 = 0, s2 = 0;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int xx = std::clamp(x + dx, 0, grey.cols - 1), yy = std::clamp(y + dy, 0, grey.rows - 1);  // replicate
          const double v = grey.at<uint8_t>(yy, xx);
          s1 += v, s2 += v * v;
        }
      const double m = s1 / 25, sd = std::sqrt(std::max(0.0, s2 / 25 - m * m));
      EXPECT_NEAR(t.at<float>(y, x), sd, 1e-3) << "at (" << x << ", " << y << ")";
    }
  // a constant image has no texture
  const cv::Mat flat(8, 8, CV_8UC1, cv::Scalar(77));
  EXPECT_EQ(cv::countNonZero(refine::texture_map(flat, 3) > 0), 0);
}

TEST(RefineSegment, ColourRegionsAndTinySegments) {
  // three flat colour regions plus a 3x3 speck: the speck is below min_segment and gets label 0
  cv::Mat img(60, 90, CV_8UC3, cv::Scalar(200, 40, 40));
  img(cv::Rect(30, 0, 30, 60)).setTo(cv::Scalar(40, 200, 40));
  img(cv::Rect(60, 0, 30, 60)).setTo(cv::Scalar(40, 40, 200));
  img(cv::Rect(10, 10, 3, 3)).setTo(cv::Scalar(255, 255, 255));
  refine::Params p;
  p.merge_below = 0;
  p.min_segment = 20;
  int n = 0;
  const cv::Mat lab = refine::segment(img, p, &n);
  EXPECT_EQ(n, 3);
  EXPECT_EQ(lab.at<int>(11, 11), 0);  // the speck is ignored
  std::set<int> seen;
  for (int x : {5, 45, 75}) seen.insert(lab.at<int>(40, x));
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen.count(0), 0u);
  // with merging the speck joins the region around it
  p.merge_below = 20;
  const cv::Mat lab2 = refine::segment(img, p, &n);
  EXPECT_EQ(n, 3);
  EXPECT_EQ(lab2.at<int>(11, 11), lab2.at<int>(40, 5));
}

// ---- which pixels change --------------------------------------------------------------------------

// A synthetic frame: left half one colour (a slanted plane), right half another colour (a second
// plane), light texture everywhere (so texture does not decide), and the hardware maps built from
// the planes with doubtful pixels (invalid, low confidence) and some confident outliers.
struct Frame {
  cv::Mat left;
  FrameResult hw;
  int w = 96, h = 64, num_disp = 32;
  std::vector<char> doubtful;  // invalid or low confidence
  static double left_plane(int x, int y) { return 10 + 0.05 * x + 0.02 * y; }
  static double right_plane(int x, int y) { return 20 - 0.03 * x + 0.04 * y; }
  double plane(int x, int y) const { return x < w / 2 ? left_plane(x, y) : right_plane(x, y); }
};

Frame make_frame(uint64_t s, int conf_threshold) {
  Frame f;
  std::mt19937_64 g(s);
  std::uniform_int_distribution<int> noise(-12, 12), pct(0, 99), conf_lo(0, conf_threshold - 1),
      conf_hi(conf_threshold, 255), wrong(0, 16 * 31);
  f.left.create(f.h, f.w, CV_8UC3);
  const size_t n = static_cast<size_t>(f.w) * f.h;
  f.hw.disp.resize(n);
  f.hw.unfilled.resize(n);
  f.hw.conf.resize(n);
  f.doubtful.assign(n, 0);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const bool a = x < f.w / 2;
      const int base[3] = {a ? 170 : 60, a ? 60 : 90, a ? 60 : 170};
      cv::Vec3b c;
      for (int k = 0; k < 3; ++k) c[k] = cv::saturate_cast<uint8_t>(base[k] + noise(g));
      f.left.at<cv::Vec3b>(y, x) = c;
      const size_t i = static_cast<size_t>(y) * f.w + x;
      const uint16_t good = static_cast<uint16_t>(std::lround(16 * f.plane(x, y)));
      const int r = pct(g);
      if (r < 15) {  // LR-invalid: the unfilled map has the marker, the final map a filled value
        f.hw.unfilled[i] = refine::kInvalid;
        f.hw.disp[i] = static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
        f.doubtful[i] = 1;
      } else if (r < 30) {  // valid, not confident, wrong
        f.hw.unfilled[i] = f.hw.disp[i] = static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_lo(g));
        f.doubtful[i] = 1;
      } else if (r < 35) {  // confident outlier: must stay
        f.hw.unfilled[i] = f.hw.disp[i] = static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
      } else {
        f.hw.unfilled[i] = f.hw.disp[i] = good;
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
      }
    }
  return f;
}

refine::Params synthetic_params() {
  refine::Params p;
  p.texture_threshold = 0;         // texture is not what this test is about
  p.doubt_share = 1;               // nor the frame's threshold (18% of the valid pixels are not
                                   // confident here, more than real frames have; RefineGuardShare.*)
  return p;
}

TEST(Refine, OnlyDoubtfulPixelsChange) {
  const uint64_t s = seed();
  refine::Params p = synthetic_params();
  for (int rep = 0; rep < 4; ++rep) {
    const Frame f = make_frame(s + rep, p.conf_threshold);
    const refine::Result r = refine::refine(f.left, f.hw, f.num_disp, p);
    int replaced = 0;
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        const size_t i = static_cast<size_t>(y) * f.w + x;
        if (!f.doubtful[i]) {
          // confident + textured + valid: never changed, whatever its value
          ASSERT_EQ(r.disp[i], f.hw.disp[i]) << "trusted pixel changed at (" << x << ", " << y << ") (CSGM_SEED=" << s + rep << ")";
          ASSERT_EQ(r.replaced.at<uint8_t>(y, x), 0);
        } else {
          ASSERT_EQ(r.doubtful.at<uint8_t>(y, x), 255);
          if (r.replaced.at<uint8_t>(y, x)) {
            ++replaced;
            // the plane's disparity, to the word's 1/16 px (next to the colour edge the segment
            // border may wander by a pixel or two: either plane)
            const double v = r.disp[i] / 16.0;
            if (std::abs(x - f.w / 2) <= 2)
              EXPECT_TRUE(std::abs(v - f.left_plane(x, y)) < 0.1 || std::abs(v - f.right_plane(x, y)) < 0.1)
                  << "at (" << x << ", " << y << ") (CSGM_SEED=" << s + rep << ")";
            else
              EXPECT_NEAR(v, f.plane(x, y), 0.1) << "at (" << x << ", " << y << ") (CSGM_SEED=" << s + rep << ")";
          } else {
            ASSERT_EQ(r.disp[i], f.hw.disp[i]);
          }
        }
      }
    // both halves get planes, so nearly every doubtful pixel is replaced
    EXPECT_EQ(r.stats.planes, 2);
    EXPECT_GT(replaced, 0.95 * r.stats.doubtful);
    EXPECT_EQ(replaced, r.stats.replaced);
  }
}

TEST(Refine, UntexturedPixelsAreDoubtfulOnlyWhenAsked) {
  const uint64_t s = seed();
  refine::Params p = synthetic_params();
  Frame f = make_frame(s, p.conf_threshold);
  // a flat (untextured) square inside the left half, confident and valid but wrong
  for (int y = 20; y < 40; ++y)
    for (int x = 10; x < 30; ++x) {
      f.left.at<cv::Vec3b>(y, x) = cv::Vec3b(170, 60, 60);
      const size_t i = static_cast<size_t>(y) * f.w + x;
      f.hw.disp[i] = f.hw.unfilled[i] = 16 * 3;
      f.hw.conf[i] = 250;
    }
  p.texture_threshold = 2.0;
  p.replace_untextured = true;
  const refine::Result on = refine::refine(f.left, f.hw, f.num_disp, p);
  p.replace_untextured = false;
  const refine::Result off = refine::refine(f.left, f.hw, f.num_disp, p);
  const size_t c = static_cast<size_t>(30) * f.w + 20;  // centre of the square: window fully flat
  EXPECT_EQ(on.replaced.at<uint8_t>(30, 20), 255);
  EXPECT_NEAR(on.disp[c] / 16.0, f.plane(20, 30), 0.1);
  EXPECT_EQ(off.replaced.at<uint8_t>(30, 20), 0);
  EXPECT_EQ(off.disp[c], f.hw.disp[c]);
}

TEST(Refine, SegmentsWithTooLittleSupportAreLeftAlone) {
  const uint64_t s = seed();
  refine::Params p = synthetic_params();
  p.merge_unsupported = false;
  Frame f = make_frame(s, p.conf_threshold);
  // the right half: every pixel doubtful except 10 confident ones (min_support is 20)
  std::mt19937_64 g(s);
  int kept = 0;
  for (int y = 0; y < f.h; ++y)
    for (int x = f.w / 2; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      const bool keep = kept < 10 && (x + y) % 97 == 0;
      kept += keep;
      f.hw.conf[i] = keep ? 255 : 0;
      if (keep) f.hw.unfilled[i] = f.hw.disp[i] = static_cast<uint16_t>(std::lround(16 * f.plane(x, y)));
    }
  ASSERT_EQ(kept, 10);
  const refine::Result r = refine::refine(f.left, f.hw, f.num_disp, p);
  const int right_label = r.labels.at<int>(f.h / 2, f.w - 5);
  ASSERT_GT(right_label, 0);
  EXPECT_EQ(r.fits[right_label].status, FitStatus::TooLittleSupport);
  for (int y = 0; y < f.h; ++y)
    for (int x = f.w / 2 + 2; x < f.w; ++x) {  // (the segment border may wander by a pixel)
      const size_t i = static_cast<size_t>(y) * f.w + x;
      ASSERT_EQ(r.disp[i], f.hw.disp[i]) << "at (" << x << ", " << y << ")";
    }
  // the left half still gets its plane
  EXPECT_EQ(r.fits[r.labels.at<int>(f.h / 2, 5)].status, FitStatus::Ok);

  // with merge_unsupported the right region has no neighbour of similar colour within the limit:
  // still left alone
  p.merge_unsupported = true;
  p.merge_max_color = 20;
  const refine::Result r2 = refine::refine(f.left, f.hw, f.num_disp, p);
  for (int y = 0; y < f.h; ++y)
    for (int x = f.w / 2 + 2; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      ASSERT_EQ(r2.disp[i], f.hw.disp[i]) << "at (" << x << ", " << y << ")";
    }
}

TEST(Refine, PlaneOutsideDisparityRangeIsNotWritten) {
  const uint64_t s = seed();
  refine::Params p = synthetic_params();
  Frame f = make_frame(s, p.conf_threshold);
  // num_disp 16: the left plane (10.0 .. 13.6) fits, the right one (18.6 .. 21.1) does not
  f.num_disp = 16;
  const refine::Result r = refine::refine(f.left, f.hw, f.num_disp, p);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (r.replaced.at<uint8_t>(y, x)) {
        EXPECT_LE(r.disp[i], 16 * 15);
      }
      if (x >= f.w / 2 + 2) {
        EXPECT_EQ(r.disp[i], f.hw.disp[i]);
      }
    }
  EXPECT_GT(r.stats.replaced, 0);
}

TEST(Refine, DeterministicAndDebugImagesConsistent) {
  const uint64_t s = seed();
  refine::Params p = synthetic_params();
  const Frame f = make_frame(s, p.conf_threshold);
  const refine::Result a = refine::refine(f.left, f.hw, f.num_disp, p), b = refine::refine(f.left, f.hw, f.num_disp, p);
  EXPECT_EQ(a.disp, b.disp);
  EXPECT_EQ(cv::countNonZero(a.labels != b.labels), 0);
  EXPECT_EQ(a.confidence.size(), cv::Size(f.w, f.h));
  EXPECT_EQ(a.texture.type(), CV_8UC1);
  EXPECT_EQ(a.labels.type(), CV_32SC1);
  EXPECT_EQ(cv::countNonZero(a.replaced), a.stats.replaced);
  EXPECT_EQ(cv::countNonZero(a.doubtful), a.stats.doubtful);
  for (int i = 0; i < f.w * f.h; ++i) ASSERT_EQ(a.confidence.data[i], f.hw.conf[i]);
  // a different seed may pick other RANSAC samples but must give the same planes here
  p.seed = 12345;
  const refine::Result c = refine::refine(f.left, f.hw, f.num_disp, p);
  for (int i = 0; i < f.w * f.h; ++i) ASSERT_NEAR(c.disp[i], a.disp[i], 2);
}

// ---- guard rails (docs/refine.md "Guard rails") ----------------------------------------------------

// One colour everywhere (a single segment) over a w x h frame; the true disparity is truth(x, y).  Of
// the pixels, 12% are LR-invalid (their final word is the pipeline's background fill of the row,
// docs/fixed_point.md s9), 18% valid but not confident (70% of them within 1 px of the truth, the
// rest anywhere), 3% confident outliers (anywhere), the rest confident and right.  `trusted_value`
// replaces the value of the confident right pixels (the pipeline seeing a surface the truth does not have).
template <class Truth, class Trusted>
Frame one_colour_frame(uint64_t s, Truth truth, Trusted trusted_value) {
  Frame f;
  std::mt19937_64 g(s);
  std::uniform_int_distribution<int> noise(-5, 5), pct(0, 99), conf_lo(0, 99), conf_hi(100, 255), wrong(0, 16 * 31);
  f.left.create(f.h, f.w, CV_8UC3);
  const size_t n = static_cast<size_t>(f.w) * f.h;
  f.hw.disp.resize(n);
  f.hw.unfilled.resize(n);
  f.hw.conf.resize(n);
  f.doubtful.assign(n, 0);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      cv::Vec3b c;
      for (int k = 0; k < 3; ++k) c[k] = cv::saturate_cast<uint8_t>(120 + noise(g));
      f.left.at<cv::Vec3b>(y, x) = c;
      const size_t i = static_cast<size_t>(y) * f.w + x;
      const int r = pct(g);
      if (r < 12) {
        f.hw.unfilled[i] = refine::kInvalid;
        f.hw.disp[i] = static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
        f.doubtful[i] = 1;
      } else if (r < 30) {
        const double t = truth(x, y) + (pct(g) - 49.5) / 50.0;
        f.hw.unfilled[i] = f.hw.disp[i] = pct(g) < 70 ? static_cast<uint16_t>(std::lround(16 * t)) : static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_lo(g));
        f.doubtful[i] = 1;
      } else if (r < 33) {
        f.hw.unfilled[i] = f.hw.disp[i] = static_cast<uint16_t>(wrong(g));
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
      } else {
        f.hw.unfilled[i] = f.hw.disp[i] = static_cast<uint16_t>(std::lround(16 * trusted_value(x, y, truth(x, y))));
        f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
      }
    }
  // the background fill: the smaller of the nearest valid words left and right in the row
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (f.hw.unfilled[i] != refine::kInvalid) continue;
      uint16_t v = refine::kInvalid;
      for (int xx = x - 1; xx >= 0; --xx)
        if (f.hw.unfilled[static_cast<size_t>(y) * f.w + xx] != refine::kInvalid) {
          v = f.hw.unfilled[static_cast<size_t>(y) * f.w + xx];
          break;
        }
      for (int xx = x + 1; xx < f.w; ++xx)
        if (f.hw.unfilled[static_cast<size_t>(y) * f.w + xx] != refine::kInvalid) {
          v = std::min(v, f.hw.unfilled[static_cast<size_t>(y) * f.w + xx]);
          break;
        }
      f.hw.disp[i] = v;
    }
  return f;
}

double wall(int x, int y) { return 10 + 0.03 * x + 0.01 * y; }
bool in_box(int x, int y) { return x >= 24 && x < 64 && y >= 16 && y < 48; }  // 40 x 32 of 96 x 64

// Guard rail 1 fires: a foreground box (d = 22) in front of a wall of the same colour is one colour
// segment; the wall's plane explains 80% of the support, so without the split it replaces the box's
// doubtful pixels.  With split_jump the segment is divided at the jump and the box gets its own plane.
TEST(RefineGuardSplit, SegmentAcrossADepthJumpIsSplit) {
  const uint64_t s = seed();
  auto truth = [](int x, int y) { return in_box(x, y) ? 22.0 : wall(x, y); };
  const Frame f = one_colour_frame(s, truth, [](int, int, double t) { return t; });
  refine::Params p = synthetic_params();
  p.ensemble = 1;
  p.local_radius = 0;  // this rail alone
  p.split_jump = 0;
  const refine::Result off = refine::refine(f.left, f.hw, f.num_disp, p);
  p.split_jump = 2;
  const refine::Result on = refine::refine(f.left, f.hw, f.num_disp, p);
  EXPECT_EQ(off.stats.segments, 1) << "(CSGM_SEED=" << s << ")";
  EXPECT_EQ(off.stats.split_segments, 0);
  EXPECT_EQ(on.stats.split_segments, 1);
  EXPECT_EQ(on.stats.segments, 2);
  int box_doubtful = 0, wrong_off = 0, right_on = 0, supported = 0, supported_right = 0;
  for (int y = 19; y < 45; ++y)
    for (int x = 27; x < 61; ++x) {  // the box, 3 px inside its edge
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (!f.doubtful[i]) continue;
      ++box_doubtful;
      wrong_off += off.replaced.data[i] && std::abs(off.disp[i] / 16.0 - 22.0) > 2;
      const bool right = on.replaced.data[i] && std::abs(on.disp[i] / 16.0 - 22.0) < 0.25;
      right_on += right;
      // a pixel whose own pipeline word is nearer the box than the wall chooses the box's part
      if (std::abs(f.hw.disp[i] / 16.0 - 22.0) < std::abs(f.hw.disp[i] / 16.0 - wall(x, y))) ++supported, supported_right += right;
    }
  ASSERT_GT(box_doubtful, 100);
  EXPECT_GT(wrong_off, 0.9 * box_doubtful) << "without the split the wall's plane is written into the box";
  // (the others, mostly the not confident pixels with a random word nearer the wall, may take the
  // wall's part: the pipeline's word decides between the parts near a pixel)
  EXPECT_GT(right_on, 0.75 * box_doubtful) << "(CSGM_SEED=" << s << ")";
  EXPECT_EQ(supported_right, supported) << "(CSGM_SEED=" << s << ")";
  // the wall away from the box (farther than the 16 px within which a pixel may choose between the
  // parts) keeps the wall's plane
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < 8; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (on.replaced.data[i]) {
        ASSERT_NEAR(on.disp[i] / 16.0, wall(x, y), 0.25) << "at (" << x << ", " << y << ")";
      }
    }
}

// Guard rail 1 does not fire on one slanted surface with noise and isolated confident outliers: no
// segment is split and the words are those without the rail.
TEST(RefineGuardSplit, OneSurfaceIsNotSplit) {
  const uint64_t s = seed();
  const Frame f = one_colour_frame(s, [](int x, int y) { return wall(x, y); }, [](int, int, double t) { return t; });
  refine::Params p = synthetic_params();
  p.split_jump = 0;
  const refine::Result off = refine::refine(f.left, f.hw, f.num_disp, p);
  p.split_jump = 2;
  const refine::Result on = refine::refine(f.left, f.hw, f.num_disp, p);
  EXPECT_EQ(on.stats.split_segments, 0) << "(CSGM_SEED=" << s << ")";
  EXPECT_EQ(on.disp, off.disp);
  EXPECT_GT(on.stats.replaced, 0.95 * on.stats.doubtful);
}

// Guard rail 2 fires: in one corner of a wall the pipeline's confident pixels sit 6 px in front of the
// wall (9% of the support: the plane is accepted, the split rail is off).  The wall's plane disagrees
// with them, so the corner's doubtful pixels keep the pipeline's value; elsewhere the plane is written.
TEST(RefineGuardLocal, PlaneThatDisagreesNearThePixelIsNotWritten) {
  const uint64_t s = seed();
  auto corner = [](int x, int y) { return x < 24 && y < 24; };
  const Frame f = one_colour_frame(s, [](int x, int y) { return wall(x, y); },
                                   [&](int x, int y, double t) { return corner(x, y) ? t + 6 : t; });
  refine::Params p = synthetic_params();
  p.ensemble = 1;
  p.split_jump = 0;  // this rail alone (the corner would be a surface of its own)
  p.local_radius = 0;
  const refine::Result off = refine::refine(f.left, f.hw, f.num_disp, p);
  p.local_radius = 8;
  p.local_agree = 0.5;
  const refine::Result on = refine::refine(f.left, f.hw, f.num_disp, p);
  ASSERT_EQ(off.stats.planes, 1) << "(CSGM_SEED=" << s << ")";
  int inner = 0, kept = 0, replaced_off = 0;
  for (int y = 0; y < 14; ++y)
    for (int x = 0; x < 14; ++x) {  // 10 px inside the corner's edges: every trusted pixel near is the corner's
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (!f.doubtful[i]) continue;
      ++inner;
      replaced_off += off.replaced.data[i] != 0;
      if (!on.replaced.data[i]) {
        ++kept;
        ASSERT_EQ(on.disp[i], f.hw.disp[i]) << "a refused plane keeps the pipeline's value, at (" << x << ", " << y << ")";
      }
    }
  ASSERT_GT(inner, 20);
  EXPECT_EQ(replaced_off, inner) << "without the rail the wall's plane is written into the corner";
  EXPECT_EQ(kept, inner) << "(CSGM_SEED=" << s << ")";
  EXPECT_GE(on.stats.local_rejected, kept);
  // away from the corner the wall's plane is still written
  for (int y = 34; y < f.h; ++y)
    for (int x = 34; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (f.doubtful[i]) {
        ASSERT_EQ(on.replaced.data[i], 255) << "at (" << x << ", " << y << ") (CSGM_SEED=" << s << ")";
      }
    }
}

// Guard rail 2 does not fire where the confident pixels agree with the plane (3% outliers): the same
// pixels are replaced with the same words as without it.
TEST(RefineGuardLocal, AgreeingPlaneIsWritten) {
  const uint64_t s = seed();
  const Frame f = make_frame(s, 100);
  refine::Params p = synthetic_params();
  p.local_radius = 0;
  const refine::Result off = refine::refine(f.left, f.hw, f.num_disp, p);
  p.local_radius = 8;
  const refine::Result on = refine::refine(f.left, f.hw, f.num_disp, p);
  int differ = 0;
  for (size_t i = 0; i < on.disp.size(); ++i) differ += on.disp[i] != off.disp[i];
  // (next to the colour edge a window may hold mostly the other half's pixels of the wandering border)
  EXPECT_LE(differ, 0.01 * off.stats.replaced) << "(CSGM_SEED=" << s << ")";
  EXPECT_LE(on.stats.local_rejected, 0.01 * off.stats.replaced);
}

// Guard rail 3 fires: a frame whose confidence is low almost everywhere (80% of the valid pixels
// under 100, as in a textureless scene) does not make 80% of its pixels doubtful: the frame's
// threshold drops until at most doubt_share of the valid pixels are below it.
TEST(RefineGuardShare, LowConfidenceFrameLowersItsThreshold) {
  const uint64_t s = seed();
  Frame f = make_frame(s, 100);
  std::mt19937_64 g(s + 1);
  std::uniform_int_distribution<int> pct(0, 99), lo(20, 99);
  long valid = 0;
  for (size_t i = 0; i < f.hw.conf.size(); ++i) {
    if (f.hw.unfilled[i] == refine::kInvalid) continue;
    ++valid;
    if (pct(g) < 80) f.hw.conf[i] = static_cast<uint16_t>(lo(g));
  }
  refine::Params p = synthetic_params();
  p.doubt_share = 0.3;
  const refine::Result r = refine::refine(f.left, f.hw, f.num_disp, p);
  const int t = r.stats.conf_threshold;
  EXPECT_LT(t, 100) << "(CSGM_SEED=" << s << ")";
  long below = 0, below_next = 0, doubtful_valid = 0;
  for (size_t i = 0; i < f.hw.conf.size(); ++i) {
    if (f.hw.unfilled[i] == refine::kInvalid) continue;
    below += f.hw.conf[i] < t;
    below_next += f.hw.conf[i] < t + 1;
    doubtful_valid += r.doubtful.data[i] != 0;
  }
  EXPECT_LE(below, 0.3 * valid);
  EXPECT_GT(below_next, 0.3 * valid) << "the threshold is the largest one within the share";
  EXPECT_EQ(doubtful_valid, below);
  // without the rail the fixed threshold of 100 applies
  p.doubt_share = 1;
  EXPECT_EQ(refine::refine(f.left, f.hw, f.num_disp, p).stats.conf_threshold, 100);
}

// Guard rail 3 does not fire on a frame whose low-confidence share (18% of the valid pixels) is
// within doubt_share: the threshold stays conf_threshold and the words are the same.
TEST(RefineGuardShare, OrdinaryFrameKeepsItsThreshold) {
  const uint64_t s = seed();
  const Frame f = make_frame(s, 100);
  refine::Params p = synthetic_params();
  const refine::Result fixed = refine::refine(f.left, f.hw, f.num_disp, p);
  p.doubt_share = 0.3;
  const refine::Result adaptive = refine::refine(f.left, f.hw, f.num_disp, p);
  EXPECT_EQ(adaptive.stats.conf_threshold, 100) << "(CSGM_SEED=" << s << ")";
  EXPECT_EQ(adaptive.disp, fixed.disp);
}

// The failure of issue 15 end to end, with the default parameters: one colour over a wall and a box
// 12 px in front of it (Plastic's folder and wall), three quarters of the frame doubtful (the wall 75%
// LR-invalid, the box's inside wholly invalid), the pipeline's confident pixels outlining the box (a
// 3 px ring) and its background fill (docs/fixed_point.md s9) right everywhere.  Without the rails
// the wall's plane (75% of the support) is written into the box: 14 points worse than the pipeline.
// With the defaults the local check refuses it there (the ring, under 5% of the segment, is no
// surface of its own, so the split does not fire); what is left (0.7 to 1.8 points for seeds 1 to 12:
// pixels next to the box's edge whose window holds more wall than ring) must stay under 2 points.
TEST(RefineGuard, PlasticLikeFrameIsNotMadeWorse) {
  const uint64_t s = seed();
  Frame f;
  std::mt19937_64 g(s);
  std::uniform_int_distribution<int> noise(-5, 5), pct(0, 99), conf_hi(150, 255);
  const size_t n = static_cast<size_t>(f.w) * f.h;
  f.left.create(f.h, f.w, CV_8UC3);
  f.hw.disp.assign(n, 0);
  f.hw.unfilled.assign(n, refine::kInvalid);
  f.hw.conf.assign(n, 0);
  auto truth = [](int x, int y) { return in_box(x, y) ? 22.0 : wall(x, y); };
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      cv::Vec3b c;
      for (int k = 0; k < 3; ++k) c[k] = cv::saturate_cast<uint8_t>(120 + noise(g));
      f.left.at<cv::Vec3b>(y, x) = c;
      const size_t i = static_cast<size_t>(y) * f.w + x;
      const bool ring = in_box(x, y) && !(x >= 27 && x < 61 && y >= 19 && y < 45);
      const bool valid = in_box(x, y) ? ring : pct(g) < 25;
      f.hw.conf[i] = static_cast<uint16_t>(conf_hi(g));
      if (valid) f.hw.unfilled[i] = static_cast<uint16_t>(std::lround(16 * truth(x, y)));
    }
  for (int y = 0; y < f.h; ++y)  // the background fill of the row
    for (int x = 0; x < f.w; ++x) {
      const size_t i = static_cast<size_t>(y) * f.w + x;
      if (f.hw.unfilled[i] != refine::kInvalid) {
        f.hw.disp[i] = f.hw.unfilled[i];
        continue;
      }
      uint16_t v = refine::kInvalid;
      for (int xx = x - 1; xx >= 0 && v == refine::kInvalid; --xx) v = f.hw.unfilled[static_cast<size_t>(y) * f.w + xx];
      uint16_t r = refine::kInvalid;
      for (int xx = x + 1; xx < f.w && r == refine::kInvalid; ++xx) r = f.hw.unfilled[static_cast<size_t>(y) * f.w + xx];
      f.hw.disp[i] = std::min(v, r);
    }
  auto bad = [&](const std::vector<uint16_t>& words) {
    int b = 0;
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        const uint16_t wd = words[static_cast<size_t>(y) * f.w + x];
        b += wd == refine::kInvalid || std::abs(wd / 16.0 - truth(x, y)) > 1;
      }
    return b;
  };
  refine::Params p;  // the defaults
  p.texture_threshold = 0;
  const refine::Result with = refine::refine(f.left, f.hw, f.num_disp, p);
  p.split_jump = 0;
  p.local_radius = 0;
  p.doubt_share = 1;
  const refine::Result without = refine::refine(f.left, f.hw, f.num_disp, p);
  const int b_hw = bad(f.hw.disp), b_with = bad(with.disp), b_without = bad(without.disp);
  std::cout << "[ plastic  ] bad > 1 px: pipeline " << b_hw << ", refined without rails " << b_without << ", with " << b_with
            << " of " << n << " (doubtful " << with.stats.doubtful << ")" << std::endl;
  EXPECT_GT(with.stats.doubtful, 0.7 * n);
  EXPECT_GT(b_without, b_hw + 0.1 * n) << "the failure is reproduced without the rails (CSGM_SEED=" << s << ")";
  EXPECT_LE(b_with, b_hw + 0.02 * n) << "(CSGM_SEED=" << s << ")";
  EXPECT_GT(with.stats.local_rejected, 0);
}

// ---- parameters --------------------------------------------------------------------------------

TEST(RefineParams, DefaultsAreValid) { EXPECT_EQ(refine::validate(refine::Params{}), ""); }

TEST(RefineParams, OutOfRangeValuesAreNamed) {
  struct Bad {
    const char* key;
    const char* value;
    const char* range_text;
  };
  for (const Bad& b : {Bad{"conf_threshold", "300", "[0, 256]"}, Bad{"texture_window", "4", "odd"},
                       Bad{"texture_window", "1", "[3, 31]"}, Bad{"ms_spatial", "0", "(0, 100]"},
                       Bad{"min_support", "2", "[3,"}, Bad{"min_inlier_ratio", "1.5", "[0, 1]"},
                       Bad{"inlier_threshold", "-1", "(0, 64]"}, Bad{"max_slant", "nan", "[0, 16]"},
                       Bad{"segmentation", "graph", "color or texture"}, Bad{"replace_untextured", "maybe", "true or false"},
                       Bad{"seed", "-3", "[0, 4294967295]"}, Bad{"ransac_iterations", "ten", "[1, 100000]"},
                       Bad{"doubt_share", "1.5", "[0, 1]"}, Bad{"split_jump", "-1", "[0, 64]"},
                       Bad{"local_radius", "65", "[0, 64]"}, Bad{"local_agree", "2", "[0, 1]"}}) {
    refine::Params p;
    const std::string m = refine::set_value(p, b.key, b.value);
    EXPECT_NE(m.find(b.key), std::string::npos) << m;
    EXPECT_NE(m.find(b.range_text), std::string::npos) << b.key << ": " << m;
    EXPECT_EQ(refine::validate(p), "") << "a rejected value must leave the parameters unchanged";
  }
  refine::Params p;
  p.max_residual = 0;
  p.texture_window = 6;
  const std::string v = refine::validate(p);
  EXPECT_NE(v.find("max_residual = 0"), std::string::npos) << v;
  EXPECT_NE(v.find("texture_window = 6"), std::string::npos) << v;
  const std::string u = refine::set_value(p, "conf", "3");
  EXPECT_NE(u.find("unknown refine parameter 'conf'"), std::string::npos) << u;
  EXPECT_NE(u.find("conf_threshold"), std::string::npos) << u;
}

TEST(RefineParams, EveryKeyRoundTrips) {
  refine::Params p;
  for (const std::string& k : refine::param_keys()) {
    const std::string v = refine::get_value(p, k);
    EXPECT_EQ(refine::set_value(p, k, v), "") << k << " = " << v;
    EXPECT_EQ(refine::get_value(p, k), v) << k;
  }
  EXPECT_EQ(refine::set_value(p, "segmentation", "texture"), "");
  EXPECT_EQ(p.segmentation, refine::Segmentation::Texture);
  EXPECT_EQ(refine::set_value(p, "conf_threshold", "120"), "");
  EXPECT_EQ(p.conf_threshold, 120);
  EXPECT_THROW(refine::get_value(p, "nope"), std::invalid_argument);
}

TEST(RefineParams, RefineRejectsBadInput) {
  const Frame f = make_frame(1, 90);
  refine::Params p;
  p.min_inlier_ratio = 2;
  try {
    refine::refine(f.left, f.hw, f.num_disp, p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_inlier_ratio"), std::string::npos) << e.what();
  }
  FrameResult short_hw = f.hw;
  short_hw.conf.pop_back();
  EXPECT_THROW(refine::refine(f.left, short_hw, f.num_disp, refine::Params{}), std::invalid_argument);
  EXPECT_THROW(refine::refine(f.left, f.hw, 0, refine::Params{}), std::invalid_argument);
  EXPECT_THROW(refine::refine(cv::Mat(f.h, f.w, CV_16UC1), f.hw, f.num_disp, refine::Params{}), std::invalid_argument);
}

// ---- a real pair ----------------------------------------------------------------------------------

// Teddy (Middlebury 2003), configuration `default` with its defaults, num_disp from the GT as `csgm
// eval` picks it: the refinement with the default parameters lowers bad > 1 px on every mask with
// colour segmentation and on the `all` mask (occlusions) with texture segmentation, and leaves every
// pixel that is not doubtful as it was.
TEST(RefineRealPair, LowersBadPixelsOnTeddy) {
  CSGM_REQUIRE_PAIR(dir, "middlebury2003", "teddy");
  LoadedPair lp;
  std::string err;
  ASSERT_TRUE(load_dataset_pair(dir, lp, err)) << err;
  CSGM_ENGINE_OR_SKIP(e, make_model_engine, "default");
  Runtime rt = e->config().defaults;
  rt.width = lp.pair.width;
  rt.height = lp.pair.height;
  rt.num_disp = num_disp_for(e->config(), lp.max_gt);
  ASSERT_EQ(validate(e->config(), rt), "");
  const FrameResult hw = e->run(lp.pair, rt);
  ASSERT_EQ(lp.masks.size(), 3u);
  for (const auto seg : {refine::Segmentation::Color, refine::Segmentation::Texture}) {
    refine::Params p;
    p.segmentation = seg;
    const refine::Result r = refine::refine(lp.left_bgr, hw, rt.num_disp, p);
    for (const auto& [name, mask] : lp.masks) {
      const Score before = score(hw.disp, lp.gt, mask), after = score(r.disp, lp.gt, mask);
      std::cout << "[ teddy    ] " << refine::segmentation_name(seg) << " " << name << ": bad1 " << before.bad1() << " -> "
                << after.bad1() << " %" << std::endl;
      if (seg == refine::Segmentation::Color || name == "all") {
        EXPECT_LT(after.bad1(), before.bad1()) << refine::segmentation_name(seg) << ", mask " << name;
      }
    }
    for (size_t i = 0; i < hw.disp.size(); ++i)
      if (!r.doubtful.data[i]) {
        ASSERT_EQ(r.disp[i], hw.disp[i]) << "pixel " << i;
      }
  }
}

}  // namespace
}  // namespace csgm::test
