// PipelineRtlP4: csgm_top of the `p4` configuration (4 paths LR, T, RL, B; 64 disparities) on
// full-size real pairs and 640 x 480 frames, bit-exact against the model on every pixel, with the
// throughput and latency printed.  Long runs: label `full`.
#include <gtest/gtest.h>

#include "Vcsgm_top_p4.h"
#include "pipeline_full_size.hpp"

namespace {

using Cfg = csgm::params::P4;
using Top = Vcsgm_top_p4;

TEST(PipelineRtlP4, MiddleburyFullSize) { csgm::rtl::run_middlebury_full_size<Cfg, Top>("p4"); }

TEST(PipelineRtlP4, VgaBackToBackOnePixelPerClock) {
  const auto p = csgm::rtl::random_pair(Cfg::MaxWidth, Cfg::MaxHeight, Cfg::MaxDisp, csgm::test::seed());
  csgm::rtl::run_full_size_pair<Cfg, Top>("p4", p, "random", csgm::rtl::kNoStalls, 3);
}

}  // namespace
