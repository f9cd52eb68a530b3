// CensusRtl: csgm_census against csgm::census (small configuration) under stalls and frame sizes.
#include <gtest/gtest.h>

#include <memory>

#include "Vcsgm_census_small.h"
#include "bits.hpp"
#include "csgm/census.hpp"
#include "csgm_test_env.hpp"
#include "scoreboard.hpp"
#include "stage_test.hpp"
#include "stream.hpp"
#include "test_images.hpp"
#include "test_trace.hpp"

namespace {

using Cfg = csgm::params::Small;
using Top = Vcsgm_census_small;
using namespace csgm::rtl;

struct InBeat {
  uint8_t l = 0, r = 0;
  bool sof = false;
};
struct OutBeat {
  uint64_t cl = 0, cr = 0;
  int grey = 0, flags = 0;
};

const auto kSizes = stage_sizes<Cfg>();

/// Expected census tokens of one frame from the model stage.
std::vector<csgm::CensusTok> model_census(const csgm::GreyPair& p) {
  csgm::Runtime rt;
  rt.width = p.width;
  rt.height = p.height;
  csgm::stream<csgm::PixelBeat> in;
  csgm::stream<csgm::CensusTok> out;
  for (int i = 0; i < p.width * p.height; ++i) {
    csgm::PixelBeat b;
    b.left = p.left[i];
    b.right = p.right[i];
    b.sof = i == 0;
    b.eol = i % p.width == p.width - 1;
    in.write(b);
  }
  auto st = std::make_unique<csgm::CensusState<Cfg>>();
  csgm::census<Cfg>(in, out, rt, *st);
  std::vector<csgm::CensusTok> v;
  while (!out.empty()) v.push_back(out.read());
  return v;
}

class CensusRtl : public StageTest {};

TEST_P(CensusRtl, MatchesModel) {
  TestDriver<Top> drv;
  StreamSource<InBeat> src(
      [&](bool v, const InBeat& b) {
        drv->in_valid_i = v;
        drv->in_left_i = b.l;
        drv->in_right_i = b.r;
        drv->in_sof_i = b.sof;
      },
      [&] { return drv->in_ready_o != 0; }, seed, st.idle);
  StreamSink<OutBeat> sink(
      [&](bool r) { drv->out_ready_i = r; },
      [&](OutBeat& b) {
        b.cl = drv->out_cl_o;
        b.cr = drv->out_cr_o;
        b.grey = drv->out_grey_o;
        b.flags = drv->out_flags_o;
        return drv->out_valid_o != 0;
      },
      seed + 1, st.backpressure);
  drv.on_drive([&] { src.drive(); sink.drive(); });
  drv.on_sample([&] { src.sample(); sink.sample(); });

  // frames 0 and 1 back to back at the case's size, frame 2 at another size after the stage drained
  struct Frame {
    int w, h;
    csgm::GreyPair pair;
  };
  std::vector<Frame> frames;
  frames.push_back({sz.w, sz.h, random_pair(sz.w, sz.h, Cfg::MaxDisp, seed + 10)});
  frames.push_back({sz.w, sz.h, random_pair(sz.w, sz.h, Cfg::MaxDisp, seed + 11)});
  const int w2 = sz.w == Cfg::MaxWidth ? 13 : Cfg::MaxWidth, h2 = sz.h == Cfg::MaxHeight ? 9 : 11;
  frames.push_back({w2, h2, random_pair(w2, h2, Cfg::MaxDisp, seed + 12)});

  Scoreboard sb("census", seed);
  drv->width_i = sz.w;
  drv->height_i = sz.h;
  drv.reset();
  size_t expected_total = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const Frame& fr = frames[f];
    if (f == 2) {
      ASSERT_TRUE(drv.run_until([&] { return sink.received.size() == expected_total; }, 200000)) << "frame 1 drain";
      drv->width_i = fr.w;
      drv->height_i = fr.h;
    }
    for (int i = 0; i < fr.w * fr.h; ++i) src.push({fr.pair.left[i], fr.pair.right[i], i == 0});
    expected_total += static_cast<size_t>(fr.w) * fr.h;
  }
  ASSERT_TRUE(drv.run_until([&] { return sink.received.size() >= expected_total; }, 2000000))
      << "timeout: " << sink.received.size() << " of " << expected_total << " beats";
  for (int i = 0; i < 50; ++i) drv.tick();  // nothing more may come
  ASSERT_EQ(drv.error_count(), 0u) << "RTL assertion failed";
  sb.check_count("output beats", static_cast<long long>(expected_total), static_cast<long long>(sink.received.size()));
  size_t k = 0;
  for (const Frame& fr : frames) {
    const auto exp = model_census(fr.pair);
    for (int i = 0; i < fr.w * fr.h && k < sink.received.size(); ++i, ++k) {
      const OutBeat& g = sink.received[k];
      const int x = i % fr.w, y = i / fr.w;
      sb.check("cl", static_cast<long long>(exp[i].cl), static_cast<long long>(g.cl), x, y);
      sb.check("cr", static_cast<long long>(exp[i].cr), static_cast<long long>(g.cr), x, y);
      sb.check("grey", exp[i].grey, g.grey, x, y);
      const int flags = (i == 0 ? 1 : 0) | (x == 0 ? 2 : 0) | (x == fr.w - 1 ? 4 : 0) | (i == fr.w * fr.h - 1 ? 8 : 0);
      sb.check("flags", flags, g.flags, x, y);
    }
  }
  EXPECT_GE(sb.checks(), static_cast<long long>(4 * expected_total));
  EXPECT_TRUE(sb.ok()) << sb.first() << " (" << sb.mismatches() << " mismatches)";
}

CSGM_STAGE_SUITE(CensusRtl, kSizes);

/// Throughput: without stalls a frame takes w*h beats plus the flush (Ry rows + Rx), one pixel per
/// clock inside the frame.
TEST(CensusRtlTiming, OnePixelPerClock) {
  TestDriver<Top> drv;
  const int w = Cfg::MaxWidth, h = 16;
  drv->width_i = w;
  drv->height_i = h;
  drv->out_ready_i = 1;
  drv.reset();
  int accepted = 0, produced = 0;
  uint64_t first = 0, last = 0;
  while (produced < w * h && drv.cycles() < 100000) {
    drv->in_valid_i = accepted < w * h;
    drv->in_sof_i = accepted == 0;
    drv->in_left_i = static_cast<uint8_t>(accepted * 7);
    drv->in_right_i = static_cast<uint8_t>(accepted * 5);
    drv->eval();
    if (drv->in_valid_i && drv->in_ready_o) {
      if (accepted == 0) first = drv.cycles();
      ++accepted;
    }
    if (drv->out_valid_o) {
      ++produced;
      last = drv.cycles();
    }
    drv.tick();
  }
  ASSERT_EQ(produced, w * h);
  const int ry = (Cfg::CensusH - 1) / 2, rx = (Cfg::CensusW - 1) / 2;
  // input accepted every cycle, output ends after the flush plus the 3-stage pipeline
  EXPECT_LE(last - first, static_cast<uint64_t>(w * h + ry * w + rx + 4));
}

}  // namespace
