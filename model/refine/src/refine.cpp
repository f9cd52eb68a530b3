// Stage `refine`: confidence + texture -> doubtful pixels; mean-shift segmentation; one robust plane
// per segment from its trustworthy pixels; doubtful pixels take the plane's disparity.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "csgm/refine.hpp"
#include "regions.hpp"

namespace csgm::refine {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The 3-channel image that is segmented: the left image (colour), or (texture picture, grey, grey).
cv::Mat segmentation_input(const cv::Mat& left, const cv::Mat& grey, const cv::Mat& texture8, const Params& p) {
  cv::Mat seg_in;
  if (p.segmentation == Segmentation::Color) {
    if (left.channels() == 3) seg_in = left;
    else cv::cvtColor(left, seg_in, cv::COLOR_GRAY2BGR);
  } else {
    cv::merge(std::vector<cv::Mat>{texture8, grey, grey}, seg_in);
  }
  return seg_in;
}

// The frame's confidence threshold: conf_threshold, lowered (doubt_share < 1) to the largest t at
// which at most doubt_share of the LR-valid pixels have conf < t.  A frame whose confidence is low
// everywhere (a textureless scene) then does not make most of its pixels doubtful.
int frame_conf_threshold(const FrameResult& hw, const Params& p) {
  if (p.doubt_share >= 1.0) return p.conf_threshold;
  std::array<long, 257> hist{};
  long valid = 0;
  for (size_t i = 0; i < hw.disp.size(); ++i)
    if (hw.unfilled[i] != kInvalid && hw.disp[i] != kInvalid) ++hist[std::min<int>(hw.conf[i], 256)], ++valid;
  const double allowed = p.doubt_share * double(valid);
  long below = 0;  // pixels with conf < t
  int t = 0;
  for (; t < p.conf_threshold; ++t) {
    if (double(below + hist[t]) > allowed) break;
    below += hist[t];
  }
  return t;
}

// Guard rail 1: split the segments of `labels` (1..ns) where the trusted disparities jump.  Trusted
// pixels (with a complete search range) of one segment at most 2 px apart (5x5 window) are connected when their disparities differ by
// at most split_jump; a component is a surface when it alone has the support a segment needs for a
// plane (min_support and min_support_ratio of the segment).  A segment with two or more surfaces is
// divided: every pixel goes to the surface nearest to it inside the segment (breadth first,
// 4-connected, ties to the lower surface); that decides which trusted pixels support which plane.
// The first surface keeps the label, the others get new ones (surfaces on one plane count as one,
// see below).  Returns the new number of labels;
// *split counts the segments divided; group[l] is the label l had before (group[l] == l: not divided).
int split_at_jumps(cv::Mat& labels, int ns, const std::vector<char>& trusted, const std::vector<float>& dsup,
                   int num_disp, const Params& p, int* split, std::vector<int>& group, std::vector<char>& not_support) {
  *split = 0;
  group.resize(ns + 1);
  for (int l = 0; l <= ns; ++l) group[l] = l;
  if (p.split_jump <= 0) return ns;
  const int w = labels.cols, h = labels.rows;
  const size_t n = static_cast<size_t>(w) * h;
  const int* lab = labels.ptr<int>(0);
  // only pixels whose search range the image border did not cut (x >= num_disp - 1) form surfaces:
  // left of that, the right view may not see the pixel at all and a confident word can be wrong
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    if (trusted[i] && lab[i] > 0 && static_cast<int>(i % w) >= num_disp - 1) parent[i] = static_cast<int>(i);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      if (parent[i] < 0) continue;
      for (int dy = 0; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          if (dy == 0 && dx <= 0) continue;
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || xx >= w || yy >= h) continue;
          const int j = yy * w + xx;
          if (parent[j] < 0 || lab[j] != lab[i] || std::abs(dsup[i] - dsup[j]) > p.split_jump) continue;
          const int a = root(i), b = root(j);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    }
  std::vector<int> seg_size(ns + 1, 0), comp_size(n, 0);
  for (size_t i = 0; i < n; ++i) {
    ++seg_size[lab[i]];
    if (parent[i] >= 0) ++comp_size[root(static_cast<int>(i))];
  }
  // surfaces per segment, in raster order of their first pixel
  std::vector<std::vector<int>> surfaces(ns + 1);
  for (size_t i = 0; i < n; ++i)
    if (parent[i] == static_cast<int>(i)) {
      const int s = lab[i];
      if (comp_size[i] >= p.min_support && double(comp_size[i]) >= p.min_support_ratio * seg_size[s]) surfaces[s].push_back(static_cast<int>(i));
    }
  // surfaces on one plane are one surface (a slanted floor whose sparse trusted pixels break into
  // pieces is not a jump): a plane is fitted to each surface of a segment that has several, and two
  // surfaces join when at least half of the pixels of one lie within inlier_threshold of the other's
  // plane
  std::vector<int> slot(n, -1);
  std::vector<std::vector<float>> cx, cy, cd;
  for (int s = 1; s <= ns; ++s)
    if (surfaces[s].size() >= 2)
      for (int r : surfaces[s]) slot[r] = static_cast<int>(cx.size()), cx.emplace_back(), cy.emplace_back(), cd.emplace_back();
  for (size_t i = 0; i < n; ++i)
    if (parent[i] >= 0) {
      const int k = slot[root(static_cast<int>(i))];
      if (k >= 0) cx[k].push_back(float(i % w)), cy[k].push_back(float(i / w)), cd[k].push_back(dsup[i]);
    }
  std::vector<FitResult> sf(cx.size());
  for (size_t k = 0; k < cx.size(); ++k) sf[k] = fit_plane(cx[k], cy[k], cd[k], p, p.seed + static_cast<uint32_t>(k));
  // a component without an acceptable plane of its own (a blob of consistent mismatches, a line) is
  // no surface
  for (int s = 1; s <= ns; ++s) {
    if (surfaces[s].size() < 2) continue;
    std::vector<int> keep;
    for (int r : surfaces[s])
      if (sf[slot[r]].status == FitStatus::Ok) keep.push_back(r);
    surfaces[s] = keep;
  }
  auto explains = [&](size_t a, size_t b) {  // a's plane explains half of b's pixels
    if (sf[a].status == FitStatus::Degenerate) return false;
    size_t in = 0;
    for (size_t q = 0; q < cx[b].size(); ++q) in += std::abs(cd[b][q] - sf[a].plane.at(cx[b][q], cy[b][q])) <= p.inlier_threshold;
    return 2 * in >= cx[b].size();
  };
  std::vector<int> sub(n, -1);  // new label of the pixels of divided segments
  std::vector<int> new_label_of_root(n, 0);
  std::vector<int> queue;
  int next = ns;
  bool any = false;
  for (int s = 1; s <= ns; ++s) {
    if (surfaces[s].size() < 2) continue;
    // join surfaces on one plane (each to the first earlier one it matches)
    const size_t m = surfaces[s].size();
    std::vector<int> rep(m);
    for (size_t a = 0; a < m; ++a) {
      rep[a] = static_cast<int>(a);
      for (size_t b = 0; b < a; ++b) {
        const size_t ka = slot[surfaces[s][a]], kb = slot[surfaces[s][b]];
        if (rep[b] == static_cast<int>(b) && (explains(ka, kb) || explains(kb, ka))) {
          rep[a] = static_cast<int>(b);
          break;
        }
      }
    }
    // the distinct planes get labels: the first keeps s
    std::vector<int> label_of(m, 0);
    int distinct = 0;
    for (size_t a = 0; a < m; ++a)
      if (rep[a] == static_cast<int>(a)) {
        label_of[a] = distinct == 0 ? s : ++next;
        if (distinct > 0) group.push_back(s);
        ++distinct;
      }
    if (distinct < 2) {
      surfaces[s].clear();  // one plane after all: not divided
      continue;
    }
    ++*split;
    any = true;
    for (size_t a = 0; a < m; ++a) new_label_of_root[surfaces[s][a]] = label_of[rep[a]];
  }
  if (!any) return ns;
  // breadth first from every surface pixel of the divided segments at once
  for (size_t i = 0; i < n; ++i)
    if (parent[i] >= 0) {
      const int r = root(static_cast<int>(i));
      if (new_label_of_root[r] > 0) sub[i] = new_label_of_root[r], queue.push_back(static_cast<int>(i));
    }
  for (size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q], x = i % w, y = i / w;
    const int nb[4] = {x + 1 < w ? i + 1 : -1, x > 0 ? i - 1 : -1, y + 1 < h ? i + w : -1, y > 0 ? i - w : -1};
    for (int j : nb)
      if (j >= 0 && sub[j] < 0 && lab[j] == lab[i] && surfaces[lab[j]].size() >= 2) sub[j] = sub[i], queue.push_back(j);
  }
  // in a divided segment only the surfaces support the planes of its parts (not the trusted pixels
  // of small components or left of num_disp - 1, whichever part they fall in)
  int* out = labels.ptr<int>(0);
  for (size_t i = 0; i < n; ++i)
    if (sub[i] > 0) {
      out[i] = sub[i];
      if (trusted[i] && (parent[i] < 0 || new_label_of_root[root(static_cast<int>(i))] == 0)) not_support[i] = 1;
    }
  return next;
}

}  // namespace

cv::Mat grey_of(const cv::Mat& left) {
  if (left.type() == CV_8UC1) return left;
  if (left.type() != CV_8UC3) throw std::invalid_argument("refine: the left image must be CV_8UC1 or CV_8UC3 (BGR)");
  cv::Mat g(left.size(), CV_8UC1);
  for (int y = 0; y < left.rows; ++y) {
    const cv::Vec3b* s = left.ptr<cv::Vec3b>(y);
    uint8_t* o = g.ptr<uint8_t>(y);
    for (int x = 0; x < left.cols; ++x) o[x] = static_cast<uint8_t>((77 * s[x][2] + 150 * s[x][1] + 29 * s[x][0] + 128) >> 8);
  }
  return g;
}

cv::Mat texture_map(const cv::Mat& grey, int window) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("texture_map: grey image must be CV_8UC1");
  if (window < 1 || window % 2 == 0) throw std::invalid_argument("texture_map: window must be odd and positive");
  const int r = window / 2;
  cv::Mat pad, sum, sq;
  cv::copyMakeBorder(grey, pad, r, r, r, r, cv::BORDER_REPLICATE);
  cv::integral(pad, sum, sq, CV_64F, CV_64F);
  cv::Mat out(grey.size(), CV_32FC1);
  const double inv = 1.0 / (double(window) * window);
  for (int y = 0; y < grey.rows; ++y) {
    const double *s0 = sum.ptr<double>(y), *s1 = sum.ptr<double>(y + window);
    const double *q0 = sq.ptr<double>(y), *q1 = sq.ptr<double>(y + window);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const double s = s1[x + window] - s1[x] - s0[x + window] + s0[x];
      const double q = q1[x + window] - q1[x] - q0[x + window] + q0[x];
      const double m = s * inv;
      o[x] = static_cast<float>(std::sqrt(std::max(0.0, q * inv - m * m)));
    }
  }
  return out;
}

cv::Mat label_picture(const cv::Mat& labels) {
  cv::Mat out(labels.size(), CV_8UC3);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (l[x] <= 0) {
        o[x] = cv::Vec3b(0, 0, 0);
        continue;
      }
      uint32_t hsh = static_cast<uint32_t>(l[x]) * 2654435761u;  // Knuth's multiplicative hash
      hsh ^= hsh >> 15;
      o[x] = cv::Vec3b(static_cast<uint8_t>(64 + (hsh & 0xBF)), static_cast<uint8_t>(64 + ((hsh >> 8) & 0xBF)),
                       static_cast<uint8_t>(64 + ((hsh >> 16) & 0xBF)));
    }
  }
  return out;
}

cv::Mat mean_shift_image(const cv::Mat& left, const Params& p) {
  const std::string bad = validate(p);
  if (!bad.empty()) throw std::invalid_argument("refine parameters: " + bad);
  const cv::Mat grey = grey_of(left);
  cv::Mat tex8;
  if (p.segmentation == Segmentation::Texture) texture_map(grey, p.texture_window).convertTo(tex8, CV_8UC1, p.texture_gain);
  return detail::mean_shift(segmentation_input(left, grey, tex8, p), p);
}

Result refine(const cv::Mat& left, const FrameResult& hw, int num_disp, const Params& p, const cv::Mat* filtered_in) {
  const std::string bad = validate(p);
  if (!bad.empty()) throw std::invalid_argument("refine parameters: " + bad);
  if (left.empty()) throw std::invalid_argument("refine: the left image is empty");
  const int w = left.cols, h = left.rows;
  const size_t n = static_cast<size_t>(w) * h;
  if (hw.disp.size() != n || hw.unfilled.size() != n || hw.conf.size() != n)
    throw std::invalid_argument("refine: the hardware maps (disp " + std::to_string(hw.disp.size()) + ", unfilled " +
                                std::to_string(hw.unfilled.size()) + ", conf " + std::to_string(hw.conf.size()) +
                                " words) do not match the " + std::to_string(w) + "x" + std::to_string(h) + " left image");
  if (num_disp < 1) throw std::invalid_argument("refine: num_disp = " + std::to_string(num_disp) + " must be positive");

  const auto t0 = Clock::now();
  Result res;
  Stats& st = res.stats;
  const cv::Mat grey = grey_of(left);

  // confidence, texture, doubtful pixels
  res.confidence.create(h, w, CV_8UC1);
  for (size_t i = 0; i < n; ++i) res.confidence.data[i] = static_cast<uint8_t>(std::min<int>(hw.conf[i], 255));
  res.texture_std = texture_map(grey, p.texture_window);
  res.texture_std.convertTo(res.texture, CV_8UC1, p.texture_gain);  // saturating, rounded
  res.doubtful.create(h, w, CV_8UC1);
  const int conf_threshold = frame_conf_threshold(hw, p);
  st.conf_threshold = conf_threshold;
  std::vector<char> trusted(n);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool valid = hw.unfilled[i] != kInvalid && hw.disp[i] != kInvalid;
      const bool confident = hw.conf[i] >= conf_threshold;
      const bool textured = res.texture_std.at<float>(y, x) >= p.texture_threshold;
      trusted[i] = valid && confident && textured;
      const bool doubt = !valid || !confident || (p.replace_untextured && !textured);
      res.doubtful.data[i] = doubt ? 255 : 0;
      st.doubtful += doubt;
    }
  st.ms_texture = ms_since(t0);

  // segmentation
  const auto t1 = Clock::now();
  if (filtered_in && (filtered_in->type() != CV_8UC3 || filtered_in->size() != left.size()))
    throw std::invalid_argument("refine: the mean-shift image given does not match the left image");
  const cv::Mat filtered =
      filtered_in ? *filtered_in : detail::mean_shift(segmentation_input(left, grey, res.texture, p), p);
  st.ms_segment = ms_since(t1);

  // one segmentation per member of the ensemble (flood-fill tolerances seg_tolerance, then
  // ensemble_tolerance_2/3), each with its planes; a doubtful pixel takes the median of the plane
  // disparities the members give it
  const auto t2 = Clock::now();
  std::vector<int> tols = {p.seg_tolerance};
  if (p.ensemble >= 2) tols.push_back(p.ensemble_tolerance_2);
  if (p.ensemble >= 3) tols.push_back(p.ensemble_tolerance_3);
  std::vector<std::vector<float>> member_d(tols.size());
  const double dmax = num_disp - 1;
  for (size_t m = 0; m < tols.size(); ++m) {
    const auto tm = Clock::now();
    detail::Regions reg = detail::grow_regions(filtered, tols[m]);
    for (int y = 0; y < h; ++y) {
      const int* l = reg.lab.ptr<int>(y);
      for (int x = 0; x < w; ++x) reg.support[l[x]] += trusted[static_cast<size_t>(y) * w + x];
    }
    if (p.merge_below > 1) detail::merge(reg, [&](int i) { return reg.size[i] < p.merge_below; });
    // a region without enough support for a plane joins its most similar neighbour (the support
    // rule of the plane fit below), so occluded and untextured patches share the plane of the surface
    // they belong to; regions that still lack support after that are left alone by the fit
    if (p.merge_unsupported)
      detail::merge(reg, [&](int i) {
        return reg.support[i] < p.min_support || double(reg.support[i]) < p.min_support_ratio * reg.size[i];
      }, p.merge_max_color);
    int ns = 0;
    cv::Mat labels = detail::final_labels(reg, p.min_segment, &ns);
    // support disparities (px) of the trusted pixels
    std::vector<float> dsup(n, 0);
    for (size_t i = 0; i < n; ++i)
      if (trusted[i]) dsup[i] = static_cast<float>(p.support_from_final ? hw.disp[i] : hw.unfilled[i]) / 16.0f;
    int split = 0;
    std::vector<int> group;
    std::vector<char> not_support(n, 0);
    const int ns_orig = ns;
    const cv::Mat labels_orig = p.split_jump > 0 ? labels.clone() : labels;
    ns = split_at_jumps(labels, ns, trusted, dsup, num_disp, p, &split, group, not_support);
    std::vector<std::vector<int>> parts(ns + 1);  // the labels a divided segment became
    for (int l = 1; l <= ns; ++l) parts[group[l]].push_back(l);
    st.ms_regions += ms_since(tm);

    // support per segment: the trusted pixels' words of the final map (3x3 median) or of the
    // LR-checked map
    std::vector<int> seg_size(ns + 1, 0);
    std::vector<std::vector<float>> sx(ns + 1), sy(ns + 1), sd(ns + 1);
    for (int y = 0; y < h; ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        ++seg_size[l[x]];
        if (l[x] > 0 && trusted[i] && !not_support[i]) {
          sx[l[x]].push_back(static_cast<float>(x));
          sy[l[x]].push_back(static_cast<float>(y));
          sd[l[x]].push_back(dsup[i]);
        }
      }
    }
    std::vector<FitResult> fits(ns + 1);
    fits[0].status = FitStatus::Ignored;
    for (int s = 1; s <= ns; ++s) {
      const int sup = static_cast<int>(sx[s].size());
      if (sup < p.min_support || double(sup) < p.min_support_ratio * seg_size[s]) {
        fits[s].status = FitStatus::TooLittleSupport;
        fits[s].support = sup;
      } else {
        fits[s] = fit_plane(sx[s], sy[s], sd[s], p, p.seed + static_cast<uint32_t>(s));
      }
    }
    // a divided segment keeps its whole plane too (all its trusted pixels, as without the split): it
    // applies where no surface of the segment is near
    std::vector<FitResult> whole(ns_orig + 1);
    for (int g = 1; g <= ns_orig; ++g) whole[g].status = FitStatus::Ignored;
    if (split > 0) {
      std::vector<std::vector<float>> wx(ns_orig + 1), wy(ns_orig + 1), wd(ns_orig + 1);
      std::vector<int> wsize(ns_orig + 1, 0);
      const int* o = labels_orig.ptr<int>(0);
      for (size_t i = 0; i < n; ++i) {
        const int g = o[i];
        if (g <= 0 || parts[g].size() < 2) continue;
        ++wsize[g];
        if (trusted[i]) wx[g].push_back(float(i % w)), wy[g].push_back(float(i / w)), wd[g].push_back(dsup[i]);
      }
      for (int g = 1; g <= ns_orig; ++g) {
        if (parts[g].size() < 2) continue;
        const int sup = static_cast<int>(wx[g].size());
        if (sup < p.min_support || double(sup) < p.min_support_ratio * wsize[g]) whole[g].status = FitStatus::TooLittleSupport;
        else whole[g] = fit_plane(wx[g], wy[g], wd[g], p, p.seed + static_cast<uint32_t>(g));
      }
    }
    // guard rail 2 (local_radius > 0): the trusted pixels of the segment (label `lab`, or with
    // whole-segment planes every pixel of original segment `g`) in the window of local_radius around
    // (x, y), sampled every local_radius / 4 pixels (none there: twice and four times the radius): at
    // least local_agree of them are within inlier_threshold of the plane.  A trusted pixel the plane
    // puts out of the right view (x < d) cannot confirm or refute it; with none within four times the
    // radius there is nothing local to disagree, and the segment's plane stands.
    const int lr = p.local_radius;
    const int* lab0 = labels.ptr<int>(0);
    const int* orig0 = labels_orig.ptr<int>(0);
    auto locally_agrees = [&](int x, int y, const Plane& pl, int lab, int g) {
      for (int r = lr; r <= 4 * lr; r *= 2) {
        const int step = std::max(1, r / 8);
        int near = 0, agree = 0;
        for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); yy += step)
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); xx += step) {
            const size_t j = static_cast<size_t>(yy) * w + xx;
            if (!trusted[j] || (lab > 0 ? lab0[j] != lab : orig0[j] != g)) continue;
            const double dj = pl.at(xx, yy);
            if (xx < dj) continue;
            ++near;
            agree += std::abs(dsup[j] - dj) <= p.inlier_threshold;
          }
        if (near > 0) return double(agree) >= p.local_agree * near;
      }
      return true;
    };
    // the plane disparity of every doubtful pixel whose segment has an accepted plane that lies in
    // [0, num_disp - 1] there and (guard rail 2) agrees with the trusted pixels near it (NaN elsewhere:
    // the pipeline's value stays unless another member gives one)
    std::vector<float>& md = member_d[m];
    md.assign(n, std::numeric_limits<float>::quiet_NaN());
    int rejected = 0;
    for (int y = 0; y < h; ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        if (!res.doubtful.data[i] || l[x] == 0) continue;
        int lab = l[x];
        const FitResult* fr = &fits[lab];
        const int g = group[lab];
        if (parts[g].size() > 1) {
          // a pixel of a divided segment: of the parts with surface pixels within 16 px, the one whose
          // plane is closest to the pipeline's own value there (an occluded pixel's filled value is the
          // background's); no surface near: the whole segment's plane
          fr = nullptr;
          double best = 1e9;
          const double v = hw.disp[i] == kInvalid ? -1e9 : hw.disp[i] / 16.0;
          for (int yy = std::max(0, y - 16); yy <= std::min(h - 1, y + 16); yy += 2)
            for (int xx = std::max(0, x - 16); xx <= std::min(w - 1, x + 16); xx += 2) {  // (every 2 px: a
              const size_t j = static_cast<size_t>(yy) * w + xx;                            // thin edge counts)
              const int c = lab0[j];
              if (!trusted[j] || not_support[j] || c <= 0 || group[c] != g || fits[c].status != FitStatus::Ok) continue;
              const double e = std::abs(fits[c].plane.at(x, y) - v);
              if (e < best) best = e, lab = c, fr = &fits[c];
            }
          if (!fr) fr = &whole[g], lab = 0;
        }
        if (fr->status != FitStatus::Ok) continue;
        const double d = fr->plane.at(x, y);
        if (!(d >= 0 && d <= dmax)) continue;
        if (lr > 0 && !locally_agrees(x, y, fr->plane, lab, g)) {
          ++rejected;
          continue;
        }
        md[i] = static_cast<float>(d);
      }
    }
    if (m == 0) {  // the debug outputs describe the first member
      res.labels = labels;
      res.fits = std::move(fits);
      st.segments = ns;
      st.split_segments = split;
      st.local_rejected = rejected;
      for (const FitResult& fr : res.fits) {
        ++st.fit_status[static_cast<int>(fr.status)];
        st.planes += fr.status == FitStatus::Ok;
      }
    }
  }

  // replacement: only doubtful pixels, only where a member has a plane; with several members the
  // median of their values (two: the mean, if they agree within inlier_threshold, else nothing)
  res.disp = hw.disp;
  res.replaced = cv::Mat::zeros(h, w, CV_8UC1);
  for (size_t i = 0; i < n; ++i) {
    if (!res.doubtful.data[i]) continue;
    float v[3];
    int k = 0;
    for (const auto& md : member_d)
      if (!std::isnan(md[i])) v[k++] = md[i];
    if (k == 0) continue;
    for (int a = 1; a < k; ++a)  // insertion sort of at most 3 values
      for (int b = a; b > 0 && v[b] < v[b - 1]; --b) std::swap(v[b], v[b - 1]);
    double d = v[k / 2];
    if (k == 2) {
      if (v[1] - v[0] > p.inlier_threshold) continue;
      d = 0.5 * (v[0] + v[1]);
    }
    res.disp[i] = static_cast<uint16_t>(std::lround(d * 16.0));
    res.replaced.data[i] = 255;
    ++st.replaced;
  }
  st.ms_fit = ms_since(t2) - st.ms_regions;
  st.ms_total = ms_since(t0);
  return res;
}

}  // namespace csgm::refine
