// The stall x size suites of testbench/rtl: one fixture and one instantiation macro for every
// stage (and the whole core), so each test file writes only its bench and its checks:
//   const auto kSizes = stage_sizes<Cfg>();
//   class FillRtl : public StageTest {};
//   TEST_P(FillRtl, MatchesModel) { ... st (Stalls), sz (SizeCase), seed ... }
//   CSGM_STAGE_SUITE(FillRtl, kSizes);
// The cases are named <Stalls>_<Size> under the prefix Small (Small/FillRtl.MatchesModel/Both_Tiny).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <tuple>
#include <vector>

#include "csgm_test_env.hpp"
#include "stream.hpp"
#include "test_images.hpp"

namespace csgm::rtl {

/// Every stall pattern of the stage suites.
inline const Stalls kAllStalls[] = {kNoStalls, kRandomIdle, kBackpressure, kBothStalls};

/// The frame sizes of the stage suites: the census window, an odd width, the largest frame (its
/// height can be cut for a slow stage).
template <class Cfg>
std::vector<SizeCase> stage_sizes(int max_height = Cfg::MaxHeight) {
  return {{"Tiny", Cfg::CensusW, Cfg::CensusH}, {"OddWidth", 37, 19}, {"MaxWidth", Cfg::MaxWidth, max_height}};
}

/// Fixture of a stall x size suite: st and sz of the case, seed printed by SetUp (CSGM_SEED).
class StageTest : public ::testing::TestWithParam<std::tuple<Stalls, SizeCase>> {
 protected:
  void SetUp() override { seed = csgm::test::seed(); }
  const Stalls st = std::get<0>(GetParam());
  const SizeCase sz = std::get<1>(GetParam());
  uint64_t seed = 0;
};

}  // namespace csgm::rtl

/// Instantiates the suite on every stall pattern x `sizes` (a container of SizeCase).
#define CSGM_STAGE_SUITE(Suite, sizes)                                                                  \
  INSTANTIATE_TEST_SUITE_P(Small, Suite,                                                                \
                           ::testing::Combine(::testing::ValuesIn(::csgm::rtl::kAllStalls),             \
                                              ::testing::ValuesIn(sizes)),                              \
                           [](const auto& info) { return ::csgm::rtl::stall_size_name(info); })
