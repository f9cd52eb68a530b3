// csgm run / eval / compare with an engine other than the model: every frame is compared with the
// model on every pixel, and a difference or a core error ends the command with exit code 4 and the
// first mismatches on stderr (docs/cli.md "Verification").  The faults come from bin/csgm_fault
// (testbench/cli/csgm_fault_main.cpp): CSGM_FAULT_FLIP flips one output bit of the engine's result,
// CSGM_FAULT_STAT sets one of its error counters; bin/csgm has no such switch.
#include <nlohmann/json.hpp>

#include <regex>

#include "cli_test_util.hpp"

namespace csgm::test {
namespace {

fs::path fault_binary() { return fs::path(CSGM_BINARY_DIR) / "bin" / "csgm_fault"; }

CmdResult run_fault(const std::string& env, const std::vector<std::string>& args, const fs::path& tmp) {
  return run_binary(fault_binary(), args, tmp, env);
}

std::vector<std::string> checked_engines() {
  std::vector<std::string> k;
  if (CSGM_EXPECT_RTL_ENGINE) k.push_back("rtl");
  if (CSGM_EXPECT_HLS_ENGINE) k.push_back("hls");
  return k;
}

class CliVerify : public ::testing::Test {
 protected:
  void SetUp() override {
    cv::Mat l, r;
    synthetic_pair(kW, kH, 4, seed(), l, r);
    cv::imwrite((tmp_ / "l.png").string(), l);
    cv::imwrite((tmp_ / "r.png").string(), r);
    cv::imwrite((tmp_ / "gt.png").string(), cv::Mat(kH, kW, CV_8UC1, cv::Scalar(4)));
  }
  std::vector<std::string> run_args(const std::string& engine, const std::string& out) const {
    return {"run", "--config", "small", "-l", (tmp_ / "l.png").string(), "-r", (tmp_ / "r.png").string(),
            "--engine", engine, "-o", (tmp_ / out).string(), "-q"};
  }
  nlohmann::json json_of(const fs::path& p) const { return nlohmann::json::parse(slurp(p)); }
  static constexpr int kW = 48, kH = 20;
  TempDir tmp_;
};

// Without a fault: exit 0, "verification" ok with 0 mismatches, and total_ms is the engine's own
// time (for rtl the simulation, sim_ms), the model's under verification.model_total_ms.
TEST_F(CliVerify, CleanRunPassesAndReportsBothTimes) {
  const auto kinds = checked_engines();
  if (kinds.empty()) GTEST_SKIP() << "neither the rtl nor the hls engine is built here";
  for (const auto& k : kinds) {
    const CmdResult r = run_fault("", run_args(k, "ok_" + k), tmp_.path());
    ASSERT_EQ(r.code, 0) << k << ": " << r.err;
    const auto j = json_of(tmp_ / ("ok_" + k) / "run.json");
    ASSERT_TRUE(j.contains("verification")) << k;
    EXPECT_EQ(j["verification"]["ok"], true) << k;
    EXPECT_EQ(j["verification"]["mismatches"], 0) << k;
    EXPECT_EQ(j["verification"]["pixels"], kW * kH) << k;
    EXPECT_EQ(j["mismatches"], 0) << k;
    EXPECT_GT(j["verification"]["model_total_ms"].get<double>(), 0.0) << k;
    EXPECT_GT(j["total_ms"].get<double>(), 0.0) << k;
    if (k == "rtl") {
      EXPECT_DOUBLE_EQ(j["total_ms"].get<double>(), j["sim_ms"].get<double>());
      EXPECT_FALSE(j.contains("stage_ms")) << "the RTL has no per-stage times";
      EXPECT_EQ(j["sideband_errors"], 0);
      EXPECT_EQ(j["status_errors"], 0);
    }
  }
  // the model itself is not compared with anything
  const CmdResult m = run_fault("", run_args("model", "ok_model"), tmp_.path());
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_FALSE(json_of(tmp_ / "ok_model" / "run.json").contains("verification"));
}

// One flipped bit in each of the three outputs: exit 4, the pixel, the output and both values on
// stderr (engine = model with the bit flipped), the results kept with the mismatch in run.json.
TEST_F(CliVerify, FlippedBitFailsRunWithThePixelAndBothValues) {
  const auto kinds = checked_engines();
  if (kinds.empty()) GTEST_SKIP() << "neither the rtl nor the hls engine is built here";
  struct Case {
    const char* out;
    const char* name;
    int x, y, bit;
  };
  const Case cases[] = {{"final", "final word", 7, 3, 0}, {"unfilled", "unfilled word", kW - 1, kH - 1, 15}, {"conf", "confidence", 0, 0, 2}};
  for (const auto& k : kinds)
    for (const auto& c : cases) {
      SCOPED_TRACE(k + " " + c.out);
      const std::string out = "bad_" + k + "_" + c.out;
      const std::string env = "CSGM_FAULT_FLIP=" + std::to_string(c.x) + "," + std::to_string(c.y) + "," + c.out + "," +
                              std::to_string(c.bit);
      const CmdResult r = run_fault(env, run_args(k, out), tmp_.path());
      EXPECT_EQ(r.code, 4) << r.err;
      EXPECT_NE(r.err.find("csgm: verification failed: engine '" + k + "' differs from the model: 1 word on 1 of " +
                           std::to_string(kW * kH) + " pixels"),
                std::string::npos)
          << r.err;
      const std::regex line("csgm: verification failed:   x " + std::to_string(c.x) + ", y " + std::to_string(c.y) + ", " +
                            c.name + ": engine ([0-9]+), model ([0-9]+)");
      std::smatch m;
      ASSERT_TRUE(std::regex_search(r.err, m, line)) << r.err;
      EXPECT_EQ(std::stoi(m[1]) ^ std::stoi(m[2]), 1 << c.bit) << r.err;
      ASSERT_TRUE(fs::exists(tmp_ / out / "run.json")) << "the results of a failed verification are kept";
      const auto j = json_of(tmp_ / out / "run.json");
      EXPECT_EQ(j["verification"]["ok"], false);
      EXPECT_EQ(j["verification"]["mismatches"], 1);
      ASSERT_EQ(j["verification"]["first_mismatches"].size(), 1u);
      const auto& f = j["verification"]["first_mismatches"][0];
      EXPECT_EQ(f["x"], c.x);
      EXPECT_EQ(f["y"], c.y);
      EXPECT_EQ(f["output"], c.name);
      EXPECT_EQ(f["engine"].get<int>() ^ f["model"].get<int>(), 1 << c.bit);
    }
}

// A core error counter (a status bit of csgm_top, an output sideband error of the HLS top): exit 4
// with the counter named, even when every pixel agrees.
TEST_F(CliVerify, CoreStatusErrorFailsRun) {
  const auto kinds = checked_engines();
  if (kinds.empty()) GTEST_SKIP() << "neither the rtl nor the hls engine is built here";
  for (const auto& k : kinds) {
    const std::string stat = k == "rtl" ? "status_errors" : "out_sideband_errors";
    const CmdResult r = run_fault("CSGM_FAULT_STAT=" + stat + "=4", run_args(k, "st_" + k), tmp_.path());
    EXPECT_EQ(r.code, 4) << k << ": " << r.err;
    EXPECT_NE(r.err.find("csgm: verification failed: engine '" + k + "' reported core errors: " + stat + " = 4"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("differs from the model"), std::string::npos) << r.err;
    const auto j = json_of(tmp_ / ("st_" + k) / "run.json");
    EXPECT_EQ(j["verification"]["ok"], false);
    EXPECT_EQ(j["verification"]["mismatches"], 0);
    EXPECT_EQ(j["verification"]["core_errors"][stat], 4);
  }
}

// eval and compare: the pair is named, the figures are still written, the exit code is 4.
TEST_F(CliVerify, FlippedBitFailsEvalAndCompare) {
  const auto kinds = checked_engines();
  if (kinds.empty()) GTEST_SKIP() << "neither the rtl nor the hls engine is built here";
  const std::string k = kinds.front();
  const std::vector<std::string> pair = {"--config", "small", "-l", (tmp_ / "l.png").string(), "-r", (tmp_ / "r.png").string(),
                                         "--gt", (tmp_ / "gt.png").string(), "--gt-scale", "1", "--engine", k, "-q"};
  for (const std::string cmd : {"eval", "compare"}) {
    SCOPED_TRACE(cmd);
    std::vector<std::string> a = {cmd};
    a.insert(a.end(), pair.begin(), pair.end());
    a.push_back("--json");
    a.push_back((tmp_ / (cmd + ".json")).string());
    const CmdResult ok = run_fault("", a, tmp_.path());
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(json_of(tmp_ / (cmd + ".json"))["verification"]["ok"], true);
    const CmdResult bad = run_fault("CSGM_FAULT_FLIP=5,6,final,3", a, tmp_.path());
    EXPECT_EQ(bad.code, 4) << bad.err;
    EXPECT_NE(bad.err.find("engine '" + k + "' differs from the model on pair '"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("x 5, y 6, final word: engine "), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("differs from the model or reported core errors on 1 of 1 pairs (1 word differs)"), std::string::npos)
        << bad.err;
    const auto j = json_of(tmp_ / (cmd + ".json"));
    EXPECT_EQ(j["verification"]["ok"], false);
    EXPECT_EQ(j["verification"]["pairs_failed"], 1);
    EXPECT_EQ(j["pairs"][0]["verification"]["mismatches"], 1);
  }
}

// The model engine is never altered by the switch (nothing to compare it with), and a malformed
// switch stops the program instead of testing nothing.
TEST_F(CliVerify, FaultSwitchOnlyTouchesCheckedEnginesAndRejectsNonsense) {
  const CmdResult m = run_fault("CSGM_FAULT_FLIP=1,1,final,0", run_args("model", "m"), tmp_.path());
  EXPECT_EQ(m.code, 0) << m.err;
  for (const std::string bad : {"CSGM_FAULT_FLIP=1,1,final", "CSGM_FAULT_FLIP=1,1,disp,0", "CSGM_FAULT_FLIP=1,1,conf,16",
                                "CSGM_FAULT_STAT=status_errors", "CSGM_FAULT_STAT==3"}) {
    const CmdResult r = run_fault(bad, run_args("model", "x"), tmp_.path());
    EXPECT_EQ(r.code, 125) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("csgm_fault: malformed"), std::string::npos) << r.err;
  }
  const auto kinds = checked_engines();
  if (kinds.empty()) return;
  const CmdResult out = run_fault("CSGM_FAULT_FLIP=" + std::to_string(kW) + ",0,final,0", run_args(kinds.front(), "o"), tmp_.path());
  EXPECT_EQ(out.code, 125) << out.err;
  EXPECT_NE(out.err.find("outside the frame"), std::string::npos) << out.err;
}

}  // namespace
}  // namespace csgm::test
