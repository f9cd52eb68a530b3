// Shared body of the full-size pipeline tests PipelineRtlDefault / PipelineRtlD128 / PipelineRtlP4 /
// PipelineRtlFolded (test_pipeline_<config>.cpp, test_pipeline_fold.cpp): one configuration's csgm_top on full-size real pairs and on
// maximum-size random frames back to back, bit-exact against the model on every pixel, with the
// frame period and latency printed and the period bounded by the census flush.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "csgm_test_env.hpp"
#include "pipeline_check.hpp"
#include "test_images.hpp"

namespace csgm::rtl {

/// `frames` copies of `p` back to back through the top of configuration Cfg (Verilated class Top);
/// `name` labels the configuration in messages.
template <class Cfg, class Top>
void run_full_size_pair(const char* name, const csgm::GreyPair& p, const char* what, const Stalls& st,
                        int frames = 1) {
  const uint64_t seed = csgm::test::seed();
  TestTopRunner<Cfg, Top> r(seed, st);
  r.reset();
  const csgm::Runtime rt = default_runtime<Cfg>(p.width, p.height);
  const auto m = run_model<Cfg>(p, rt);
  ASSERT_TRUE(r.configure(rt));
  for (int f = 0; f < frames; ++f) r.push(frame_beats(p));
  const size_t n = static_cast<size_t>(frames) * p.width * p.height;
  ASSERT_TRUE(r.run_to(n)) << what;
  Scoreboard sb(std::string("pipeline ") + name + " " + what, seed);
  size_t k = 0;
  for (int f = 0; f < frames; ++f) check_frame(sb, m, r.out(), k);
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
  if (frames > 1) {
    const auto& sof = r.stats().sof_cycles;
    const double period = static_cast<double>(sof.back() - sof.front()) / (frames - 1);
    std::cout << "[ timing   ] " << name << " " << what << " " << p.width << "x" << p.height << ": " << period
              << " cycles/frame = " << period / (p.width * p.height) << " cycles/pixel, latency "
              << r.out()[0].cycle - sof[0] << " cycles" << std::endl;
    // the only gap between frames is the census flush (Ry rows + Rx beats); lane folding: a pixel
    // every LaneGroups cycles
    const int ry = (Cfg::CensusH - 1) / 2, rx = (Cfg::CensusW - 1) / 2;
    EXPECT_LE(period, static_cast<double>(Cfg::LaneGroups) * (static_cast<double>(p.width) * (p.height + ry) + rx + 4));
  }
}

/// Teddy and cones of Middlebury 2003 at full size (cropped to the configuration's maximum), both
/// stalls; skips, saying so, when neither pair is there.
template <class Cfg, class Top>
void run_middlebury_full_size(const char* name) {
  int done = 0;
  for (const char* scene : {"teddy", "cones"}) {
    const auto p = load_pair(csgm::test::pair_dir("middlebury2003", scene), Cfg::MaxWidth, Cfg::MaxHeight);
    if (p.width == 0) continue;
    run_full_size_pair<Cfg, Top>(name, p, scene, kBothStalls);
    ++done;
  }
  if (done == 0) GTEST_SKIP() << "no Middlebury 2003 pairs under " << csgm::test::datasets_dir();
}

}  // namespace csgm::rtl
