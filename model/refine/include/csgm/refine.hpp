// Stage `refine` (software only, after the hardware pipeline): the segment-based plane refinement
// of Humenberger et al. 2010.  Doubtful disparities (low WTA confidence, untextured, or invalid after
// the LR check) are replaced by the disparity of a plane fitted robustly to the trustworthy pixels of
// the image segment they lie in.  Every other pixel keeps its hardware word exactly.
// See docs/refine.md.  Not kernel code: whole frames, floating point, OpenCV and Eigen.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "csgm/engine.hpp"

namespace csgm::refine {

inline constexpr uint16_t kInvalid = 0xFFFF;  // docs/fixed_point.md s11

/// What is segmented: the left colour image (mean shift in x, y, B, G, R) or the texture image
/// (mean shift in x, y, texture, grey; works with monochrome cameras).
enum class Segmentation { Color, Texture };
const char* segmentation_name(Segmentation s);  // "color", "texture"

/// Every knob of the refinement.  The defaults are the values docs/refine.md measures with.
struct Params {
  Segmentation segmentation = Segmentation::Color;

  // -- which pixels are doubtful --------------------------------------------------------------
  int conf_threshold = 100;         // conf (0..255, docs/fixed_point.md s7) below this: not confident ...
  double doubt_share = 0.1;         // ... and below the frame's own threshold: the largest t such that
                                    // at most this share of the LR-valid pixels has conf < t (1 = off)
  int texture_window = 5;           // odd side of the window of the windowed standard deviation
  double texture_threshold = 1.0;   // grey-level standard deviation below this: untextured

  // -- segmentation ----------------------------------------------------------------------------
  double ms_spatial = 7;            // mean-shift spatial radius (pixels)
  double ms_range = 9;              // mean-shift range radius (colour / grey-level units)
  int ms_levels = 1;                // mean-shift pyramid levels (cv::pyrMeanShiftFiltering maxLevel)
  int seg_tolerance = 4;            // neighbours join a segment if every filtered channel differs <= this
  int ensemble = 3;                 // segmentations combined (1..3): seg_tolerance, then these two
  int ensemble_tolerance_2 = 3;
  int ensemble_tolerance_3 = 12;
  int merge_below = 80;             // regions with fewer pixels join their most similar neighbour (0 = off)
  int min_segment = 60;             // segments still smaller after merging are ignored (never refined)
  bool merge_unsupported = true;    // refine(): regions with too little support (min_support,
                                    // min_support_ratio) join their most similar neighbour first ...
  double merge_max_color = 1e6;     // ... if their mean colours differ by at most this (Euclidean)
  double texture_gain = 8;          // texture image for display / segmentation: 8-bit = gain * stddev

  // -- plane fit -------------------------------------------------------------------------------
  bool support_from_final = false;  // support disparities from the final map (after the median) rather
                                    // than the LR-checked map (the same pixels either way)
  int min_support = 20;             // at least this many confident, textured, valid pixels ...
  double min_support_ratio = 0.05;  // ... and at least this fraction of the segment
  int ransac_iterations = 200;      // RANSAC hypotheses per segment
  double inlier_threshold = 0.75;   // |d - plane| (px) for an inlier
  double min_inlier_ratio = 0.7;    // accepted planes explain at least this fraction of the support
  double max_slant = 1.0;           // |dd/dx| and |dd/dy| (px of disparity per pixel) at most
  double max_residual = 0.7;        // RMS residual of the inliers (px) at most
  uint32_t seed = 1;                // RANSAC seed; segment k uses seed + k (deterministic)

  // -- guard rails (docs/refine.md) -------------------------------------------------------------
  double split_jump = 2;            // split segments where trusted disparities within 2 px of each other
                                    // differ by more than this (px; 0 = off)
  int local_radius = 16;            // a plane replaces a pixel only if the trusted pixels of its segment
                                    // within this radius (px; 0 = off) agree with it ...
  double local_agree = 0.6;         // ... at least this share of them are within inlier_threshold of it

  // -- replacement -----------------------------------------------------------------------------
  bool replace_untextured = true;   // untextured pixels are doubtful even when confident
};

/// "" when every value is in range, else one line per problem naming the key, the value and the range.
std::string validate(const Params& p);

/// Set one parameter from text ("conf_threshold", "90"); "" or a message naming the key and the range
/// (unknown keys list the known ones).  Also "segmentation" = color|texture.
std::string set_value(Params& p, const std::string& key, const std::string& value);
/// Value of a key as text; throws std::invalid_argument for an unknown key.
std::string get_value(const Params& p, const std::string& key);
/// Every key set_value accepts, in the order docs/refine.md lists them.
const std::vector<std::string>& param_keys();

/// A plane d(x, y) = a x + b y + c in image coordinates (pixels, disparity in px).
struct Plane {
  double a = 0, b = 0, c = 0;
  double at(double x, double y) const { return a * x + b * y + c; }
};

/// Why a segment did (not) get a plane.
enum class FitStatus { Ok, Ignored, TooLittleSupport, TooFewInliers, TooSlanted, ResidualTooLarge, Degenerate };
const char* fit_status_name(FitStatus s);

struct FitResult {
  FitStatus status = FitStatus::Degenerate;
  Plane plane;
  int support = 0;     // points offered
  int inliers = 0;     // of the final plane
  double rms = 0;      // RMS residual of the inliers (px)
  float x0 = 0, x1 = -1, y0 = 0, y1 = -1;  // bounding box of the inliers
};

/// Robust plane fit: RANSAC (minimal samples of 3 points, `iterations` hypotheses drawn with a
/// std::mt19937 seeded with `seed`, the largest inlier set wins, ties to the smaller residual), then
/// least squares on the inliers, re-selecting inliers twice.  Checks min_inlier_ratio, max_slant,
/// max_residual (min_support is checked by the caller, which knows the segment size).
/// x, y, d: equal lengths.  inliers (if given) receives 1 for the inliers of the final plane.
FitResult fit_plane(const std::vector<float>& x, const std::vector<float>& y, const std::vector<float>& d,
                    const Params& p, uint32_t seed, std::vector<char>* inliers = nullptr);

/// Windowed standard deviation of a grey image (CV_8UC1) over a `window` x `window` box, replicated
/// border, CV_32FC1.
cv::Mat texture_map(const cv::Mat& grey, int window);

/// Segment labels (CV_32SC1): 1..n for kept segments, 0 for pixels of ignored (tiny) segments.
/// `image8` is CV_8UC3; neighbours (4-connected) of the mean-shift filtered image join when every
/// channel differs by at most seg_tolerance; regions under merge_below pixels join the adjacent region
/// of the closest mean colour; segments still under min_segment pixels get 0.
cv::Mat segment(const cv::Mat& image8, const Params& p, int* num_segments = nullptr);

struct Stats {
  int segments = 0;         // kept segments (first ensemble member, as labels and fits)
  int planes = 0;           // of them with an accepted plane
  int doubtful = 0;         // pixels that were candidates for replacement
  int replaced = 0;         // pixels that got the plane's disparity
  int fit_status[7] = {};   // segments per FitStatus
  int conf_threshold = 0;   // the frame's confidence threshold (conf_threshold, or lower by doubt_share)
  int split_segments = 0;   // segments split at disparity jumps (first ensemble member)
  int local_rejected = 0;   // doubtful pixels whose plane the local check refused (first ensemble member)
  // times: doubt masks + texture, mean shift, regions + merging (all members), plane fits + replacement
  double ms_texture = 0, ms_segment = 0, ms_regions = 0, ms_fit = 0, ms_total = 0;
};

struct Result {
  std::vector<uint16_t> disp;  // refined words, docs/fixed_point.md s11 (0xFFFF invalid)
  cv::Mat confidence;          // CV_8UC1: the hardware confidence word
  cv::Mat texture;             // CV_8UC1: saturate(texture_gain * stddev)
  cv::Mat texture_std;         // CV_32FC1: windowed standard deviation
  cv::Mat labels;              // CV_32SC1: segment labels of the first ensemble member, 0 = ignored
  cv::Mat doubtful;            // CV_8UC1: 255 where a pixel was a candidate (not confident, untextured or invalid)
  cv::Mat replaced;            // CV_8UC1: 255 where the plane's disparity was written
  std::vector<FitResult> fits;  // per label (index 0: the ignored pixels)
  Stats stats;
};

/// Refine one frame.  left: the left image the pipeline saw, CV_8UC3 BGR (colour segmentation) or
/// CV_8UC1 grey (then both modes segment grey-based images).  hw: the engine's FrameResult of that
/// frame (disp, unfilled and conf, width*height each).  num_disp: the runtime num_disp of the frame.
/// Throws std::invalid_argument on invalid params (the validate() text) or inconsistent sizes.
/// filtered (optional): mean_shift_image(left, p) computed beforehand (tuning reuses it).
Result refine(const cv::Mat& left, const FrameResult& hw, int num_disp, const Params& p,
              const cv::Mat* filtered = nullptr);

/// The mean-shift filtered image refine() segments (depends on segmentation, ms_*, texture_window,
/// texture_gain only).
cv::Mat mean_shift_image(const cv::Mat& left, const Params& p);

/// Colour picture of a label image (label 0 black), colours from a fixed hash of the label.
cv::Mat label_picture(const cv::Mat& labels);

/// docs/fixed_point.md s1: Y = (77 R + 150 G + 29 B + 128) >> 8 of a BGR image; grey is returned as is.
cv::Mat grey_of(const cv::Mat& left);

}  // namespace csgm::refine
