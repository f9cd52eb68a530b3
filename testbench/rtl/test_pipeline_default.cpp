// PipelineRtlDefault: csgm_top of the `default` configuration (64 disparities, 32-row stripes) on
// full-size real pairs and a 640 x 480 frame, bit-exact against the model on every pixel, with the
// throughput and latency printed.  Long runs: label `full`.
#include <gtest/gtest.h>

#include "Vcsgm_top_default.h"
#include "pipeline_full_size.hpp"

namespace {

using Cfg = csgm::params::Default;
using Top = Vcsgm_top_default;

TEST(PipelineRtlDefault, MiddleburyFullSize) { csgm::rtl::run_middlebury_full_size<Cfg, Top>("default"); }

TEST(PipelineRtlDefault, VgaBackToBackOnePixelPerClock) {
  const auto p = csgm::rtl::random_pair(Cfg::MaxWidth, Cfg::MaxHeight, Cfg::MaxDisp, csgm::test::seed());
  csgm::rtl::run_full_size_pair<Cfg, Top>("default", p, "random", csgm::rtl::kNoStalls, 3);
}

}  // namespace
