// Shared helpers for every test: the seed (CSGM_SEED, always printed), the dataset folder
// (CSGM_DATASETS, else ../shared/datasets) and skipping with a reason where data is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace csgm::test {

/// Seed for random tests: $CSGM_SEED if set, else `fallback`.  Printed so a failure can be replayed.
inline uint64_t seed(uint64_t fallback = 20261214) {
  uint64_t s = fallback;
  if (const char* e = std::getenv("CSGM_SEED")) s = std::strtoull(e, nullptr, 0);
  std::cout << "[ seed     ] CSGM_SEED=" << s << std::endl;
  ::testing::Test::RecordProperty("seed", std::to_string(s));
  return s;
}

inline std::filesystem::path datasets_dir() {
  if (const char* e = std::getenv("CSGM_DATASETS")) return e;
  return CSGM_DATASETS_DIR;
}

/// Path of a dataset pair folder, e.g. pair_dir("middlebury2003", "teddy"); empty if absent.
inline std::filesystem::path pair_dir(const std::string& set, const std::string& scene) {
  auto p = datasets_dir() / set / scene;
  return std::filesystem::exists(p / "left.png") ? p : std::filesystem::path();
}

inline bool trace_enabled() {
  const char* e = std::getenv("CSGM_TRACE");
  return e && std::string(e) == "1";
}

}  // namespace csgm::test

/// Skip the current test, saying which data is missing.
#define CSGM_REQUIRE_PAIR(dir, set, scene)                                                          \
  const std::filesystem::path dir = ::csgm::test::pair_dir(set, scene);                             \
  if (dir.empty())                                                                                  \
    GTEST_SKIP() << "dataset pair " << set << "/" << scene << " not found under "                   \
                 << ::csgm::test::datasets_dir() << " (set CSGM_DATASETS); skipping"

// `auto var = make(name)` for an engine factory (make_model_engine, make_hls_engine) that returns
// null for a configuration this build leaves out (CSGM_MODEL_CONFIGS, CSGM_HLS_ENGINE_CONFIGS):
// the test is skipped, saying which engine and which cache variable, instead of failing.
#define CSGM_ENGINE_OR_SKIP(var, make, name)                                                        \
  auto var = make(name);                                                                            \
  if (!var)                                                                                         \
    GTEST_SKIP() << #make "(\"" << name << "\"): configuration not built in this build "           \
                 << "(CSGM_MODEL_CONFIGS / CSGM_HLS_ENGINE_CONFIGS); skipping"
