// PipelineRtlD128: csgm_top of the `d128` configuration (128 disparities, 32-row stripes, up to
// 1280 x 720) on full-size real pairs and 1280 x 720 frames, bit-exact against the model on every
// pixel, with the throughput and latency printed.  Long runs: label `full`.
#include <gtest/gtest.h>

#include "Vcsgm_top_d128.h"
#include "pipeline_full_size.hpp"

namespace {

using Cfg = csgm::params::D128;
using Top = Vcsgm_top_d128;

TEST(PipelineRtlD128, MiddleburyFullSize) { csgm::rtl::run_middlebury_full_size<Cfg, Top>("d128"); }

TEST(PipelineRtlD128, HdBackToBackOnePixelPerClock) {
  const auto p = csgm::rtl::random_pair(Cfg::MaxWidth, Cfg::MaxHeight, Cfg::MaxDisp, csgm::test::seed());
  csgm::rtl::run_full_size_pair<Cfg, Top>("d128", p, "random", csgm::rtl::kNoStalls, 2);
}

}  // namespace
