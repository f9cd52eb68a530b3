// PipelineRtlFolded: csgm_top of a lane-folded board-size configuration (CSGM_TEST_CFG /
// CSGM_TEST_TOP: default_l16, pynqz2; testbench/rtl/CMakeLists.txt) on full-size real pairs under
// both stalls and on a maximum-size random frame three times back to back (the frame period is
// LaneGroups cycles per pixel plus the census flush), bit-exact against the model on every pixel.
// Long runs: label `full`.
#include <gtest/gtest.h>

#include CSGM_TEST_TOP_HEADER
#include "pipeline_full_size.hpp"

namespace {

using Cfg = csgm::params::CSGM_TEST_CFG;
using Top = CSGM_TEST_TOP;

TEST(PipelineRtlFolded, MiddleburyFullSize) { csgm::rtl::run_middlebury_full_size<Cfg, Top>(Cfg::Name); }

TEST(PipelineRtlFolded, MaxSizeBackToBack) {
  const auto p = csgm::rtl::random_pair(Cfg::MaxWidth, Cfg::MaxHeight, Cfg::MaxDisp, csgm::test::seed());
  csgm::rtl::run_full_size_pair<Cfg, Top>(Cfg::Name, p, "random", csgm::rtl::kNoStalls, 3);
}

}  // namespace
