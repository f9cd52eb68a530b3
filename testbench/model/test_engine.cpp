// Suite ModelEngine: the whole streaming model behind make_model_engine() against the whole-frame
// reference, on real pairs at their own size (configuration `default`) and on random frames of
// changing sizes through one engine (state reused frame after frame).
#include <gtest/gtest.h>

#include "model_test_util.hpp"

namespace csgm::test {
namespace {

/// First pixel where two maps differ, as text, or "".
std::string first_diff(const char* what, const std::vector<uint16_t>& m, const std::vector<uint16_t>& r, int w) {
  if (m.size() != r.size()) return std::string(what) + ": size " + std::to_string(m.size()) + " vs " + std::to_string(r.size());
  for (size_t i = 0; i < m.size(); ++i)
    if (m[i] != r[i]) {
      std::ostringstream os;
      os << what << ": first mismatch at x=" << i % w << " y=" << i / w << ": model=" << m[i] << " reference=" << r[i];
      return os.str();
    }
  return "";
}

/// Engine vs reference on one frame: the final map, the unfilled map and the confidence.
void engine_vs_reference(Engine& e, const GreyPair& p, const Runtime& rt, uint64_t s, const std::string& what) {
  const ConfigInfo& c = e.config();
  const FrameResult m = e.run(p, rt);
  const ref::Result r = ref::run(c, p, rt, {false});
  EXPECT_EQ(m.framing_errors, 0);
  for (const std::string& d : {first_diff("final map", m.disp, r.disp, p.width),
                               first_diff("unfilled map", m.unfilled, r.unfilled, p.width),
                               first_diff("confidence", m.conf, r.wta.conf, p.width)})
    EXPECT_EQ(d, "") << "engine " << c.name << ", " << what << ", " << describe(rt) << " (CSGM_SEED=" << s << ")";
  // a real pair should give a mostly valid map: a guard against comparing two empty results
  size_t valid = 0;
  for (uint16_t v : r.disp) valid += v != ref::kInvalid;
  EXPECT_GT(valid, r.disp.size() / 2) << what << ": fewer than half of the pixels valid";
}

/// The real pair at its own size, cropped to the configuration's largest frame if needed.
bool load_for(const ConfigInfo& c, const PairName& pn, GreyPair& p) {
  const auto dir = pair_dir(pn.set, pn.scene);
  if (dir.empty()) return false;
  GreyPair full;
  std::string err;
  if (!load_pair(dir, full, err)) {
    ADD_FAILURE() << err;
    return false;
  }
  const int w = std::min(full.width, c.max_width), h = std::min(full.height, c.max_height);
  p = crop(full, (full.width - w) / 2, (full.height - h) / 2, w, h);
  return true;
}

}  // namespace

// Tsukuba (384 x 288) and Teddy (450 x 375) whole, configuration `default` (64 disparities), the
// configuration's defaults: every pixel of the final map equals the reference.
TEST(ModelEngine, RealPairEqualsReference) {
  const uint64_t s = seed();
  CSGM_ENGINE_OR_SKIP(e, make_model_engine, "default");
  int found = 0;
  for (const PairName& pn : {PairName{"middlebury2003", "tsukuba"}, PairName{"middlebury2003", "teddy"}}) {
    GreyPair p;
    if (!load_for(e->config(), pn, p)) continue;
    ++found;
    engine_vs_reference(*e, p, default_runtime(e->config(), p.width, p.height), s, std::string(pn.set) + "/" + pn.scene);
  }
  if (found == 0) GTEST_SKIP() << "tsukuba / teddy not found under " << datasets_dir() << " (set CSGM_DATASETS); skipping";
}

// Every real pair, configuration `default`, defaults and two random runtime settings (label full).
TEST(ModelEngine, RealPairsSweep) {
  const uint64_t s = seed();
  Rng g(s);
  CSGM_ENGINE_OR_SKIP(e, make_model_engine, "default");
  int found = 0;
  for (const PairName& pn : real_pairs()) {
    GreyPair p;
    if (!load_for(e->config(), pn, p)) continue;
    ++found;
    const std::string what = std::string(pn.set) + "/" + pn.scene;
    engine_vs_reference(*e, p, default_runtime(e->config(), p.width, p.height), s, what);
    for (int i = 0; i < 2; ++i) {
      Runtime rt = random_runtime(e->config(), g, p.width, p.height);
      rt.uniqueness = std::min(rt.uniqueness, 20);  // keep most pixels valid (see the guard)
      rt.lr_tol = std::max(rt.lr_tol, 1);
      rt.num_disp = e->config().max_disp;
      rt.p1 = std::min(rt.p1, 30);
      rt.p2 = std::max(rt.p2, rt.p1);
      engine_vs_reference(*e, p, rt, s, what);
    }
  }
  if (found == 0) GTEST_SKIP() << "no dataset pair found under " << datasets_dir() << "; skipping";
}

// The engine of every configuration of scripts/params/csgm_params.toml (including the ones of the
// evaluation sweeps) on Tsukuba cropped to the configuration, with its defaults (label full).
TEST(ModelEngine, EveryConfigurationSweep) {
  const uint64_t s = seed();
  const auto dir = pair_dir("middlebury2003", "tsukuba");
  if (dir.empty()) GTEST_SKIP() << "tsukuba not found under " << datasets_dir() << "; skipping";
  int built = 0;
  for (const ConfigInfo& c : all_configs()) {
    auto e = make_model_engine(c.name);
    if (!e) {  // not in CSGM_MODEL_CONFIGS of this build
      std::cout << "[ skip     ] " << c.name << ": its model engine is not built (CSGM_MODEL_CONFIGS)" << std::endl;
      continue;
    }
    ++built;
    GreyPair p;
    ASSERT_TRUE(load_for(c, {"middlebury2003", "tsukuba"}, p));
    engine_vs_reference(*e, p, default_runtime(c, p.width, p.height), s, "middlebury2003/tsukuba");
  }
  EXPECT_GT(built, 0) << "no model engine is built";
}

// One engine of `small` over frames whose size and settings change every frame: stale state from
// a larger or different frame must not leak into the next.
TEST(ModelEngine, StateDoesNotLeakBetweenFrames) {
  const uint64_t s = seed();
  Rng g(s);
  auto e = make_model_engine("small");
  ASSERT_TRUE(e);
  const ConfigInfo& c = e->config();
  for (int f = 0; f < 8; ++f) {
    const int w = f % 2 ? c.max_width : uniform(g, c.r_width.lo, 40);
    const int h = f % 2 ? c.max_height : uniform(g, c.r_height.lo, 20);
    const Runtime rt = random_runtime(c, g, w, h);
    const GreyPair p = random_pair(g, w, h, f % 3 ? Scene::Stereo : Scene::Noise, rt.num_disp);
    const FrameResult m = e->run(p, rt);
    const ref::Result r = ref::run(c, p, rt, {false});
    EXPECT_EQ(first_diff("final map", m.disp, r.disp, w), "") << "frame " << f << ", " << describe(rt) << " (CSGM_SEED=" << s << ")";
    EXPECT_EQ(first_diff("unfilled map", m.unfilled, r.unfilled, w), "") << "frame " << f;
    EXPECT_EQ(first_diff("confidence", m.conf, r.wta.conf, w), "") << "frame " << f;
  }
}

}  // namespace csgm::test
