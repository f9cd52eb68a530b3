// Google Benchmark: the streaming model per stage and whole, next to OpenCV StereoSGBM on the same
// pair in the same process, one thread.  Pair: middlebury2003/teddy from $CSGM_DATASETS or
// ../shared/datasets; else the Aloe pair of opencv-doc scaled to 1/4 (the benchmark says which).
//
//   build/bin/csgm_bench_model --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Per-stage times are reported as counters of BM_Model (the C-simulation schedule runs the stages
// one after the other, so each is timed on its own).  Three figures of the model: BM_Model, frames
// of one engine (after a warm-up frame); BM_ModelFirstFrame, the first frame of a fresh process,
// which is what `csgm run` is; BM_ModelNewEngine, a new engine per frame in a process that has run
// frames before (an eval worker, the model that checks an RTL or HLS frame).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "csgm/engine.hpp"

namespace {

struct BenchPair {
  std::string name;
  cv::Mat left_bgr, right_bgr;
  csgm::GreyPair grey;
  int num_disp = 64;
};

std::vector<uint8_t> to_grey(const cv::Mat& bgr) {
  std::vector<uint8_t> g(bgr.total());
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);  // docs/fixed_point.md s1
      g[static_cast<size_t>(y) * bgr.cols + x] = static_cast<uint8_t>((77 * p[2] + 150 * p[1] + 29 * p[0] + 128) >> 8);
    }
  return g;
}

const BenchPair& pair() {
  static const BenchPair p = [] {
    BenchPair b;
    namespace fs = std::filesystem;
    fs::path ds = std::getenv("CSGM_DATASETS") ? fs::path(std::getenv("CSGM_DATASETS")) : fs::path(CSGM_DATASETS_DIR);
    fs::path teddy = ds / "middlebury2003" / "teddy";
    if (fs::exists(teddy / "left.png")) {
      b.name = "middlebury2003/teddy 450x375 D=64";
      b.left_bgr = cv::imread((teddy / "left.png").string(), cv::IMREAD_COLOR);
      b.right_bgr = cv::imread((teddy / "right.png").string(), cv::IMREAD_COLOR);
    } else {
      fs::path aloe = fs::path(CSGM_OPENCV_DATA_DIR);
      cv::Mat l = cv::imread((aloe / "aloeL.jpg").string(), cv::IMREAD_COLOR);
      cv::Mat r = cv::imread((aloe / "aloeR.jpg").string(), cv::IMREAD_COLOR);
      if (l.empty() || r.empty()) throw std::runtime_error("no benchmark pair: neither teddy nor opencv-doc's Aloe found");
      cv::resize(l, b.left_bgr, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
      cv::resize(r, b.right_bgr, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
      b.name = "opencv-doc Aloe 1/4 D=64 (teddy not found)";
    }
    b.grey.width = b.left_bgr.cols;
    b.grey.height = b.left_bgr.rows;
    b.grey.left = to_grey(b.left_bgr);
    b.grey.right = to_grey(b.right_bgr);
    std::fprintf(stderr, "benchmark pair: %s\n", b.name.c_str());
    return b;
  }();
  return p;
}

void BM_Model(benchmark::State& state, const char* config) {
  const BenchPair& p = pair();
  auto eng = csgm::make_model_engine(config);
  csgm::Runtime rt = eng->config().defaults;
  rt.width = p.grey.width;
  rt.height = p.grey.height;
  rt.num_disp = p.num_disp;
  double stage[csgm::kNumModelStages] = {};
  eng->run(p.grey, rt);  // warm-up: first touch of buffers and stream storage
  for (auto _ : state) {
    csgm::FrameResult r = eng->run(p.grey, rt);
    benchmark::DoNotOptimize(r.disp.data());
    for (int i = 0; i < csgm::kNumModelStages; ++i) stage[i] += r.stage_ms[i];
  }
  for (int i = 0; i < csgm::kNumModelStages; ++i)
    state.counters[std::string(csgm::Engine::stage_name(i)) + "_ms"] =
        benchmark::Counter(stage[i] / static_cast<double>(state.iterations()));
  state.counters["px_per_s"] = benchmark::Counter(static_cast<double>(p.grey.width) * p.grey.height,
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(p.name);
}

void set_stage_counters(benchmark::State& state, const double* stage_sum, double n) {
  for (int i = 0; i < csgm::kNumModelStages; ++i)
    state.counters[std::string(csgm::Engine::stage_name(i)) + "_ms"] = benchmark::Counter(stage_sum[i] / n);
}

csgm::Runtime bench_runtime(const char* config, const BenchPair& p) {
  csgm::Runtime rt = csgm::make_model_engine(config)->config().defaults;
  rt.width = p.grey.width;
  rt.height = p.grey.height;
  rt.num_disp = p.num_disp;
  return rt;
}

// A new engine each iteration, one frame with it: the engine's construction and the first frame of
// its state and streams, in a process that has run frames before (as every pair of an RTL/HLS
// check or every worker of `csgm eval --threads N`).
void BM_ModelNewEngine(benchmark::State& state, const char* config) {
  const BenchPair& p = pair();
  const csgm::Runtime rt = bench_runtime(config, p);
  double stage[csgm::kNumModelStages] = {};
  for (auto _ : state) {
    auto eng = csgm::make_model_engine(config);
    csgm::FrameResult r = eng->run(p.grey, rt);
    benchmark::DoNotOptimize(r.disp.data());
    for (int i = 0; i < csgm::kNumModelStages; ++i) stage[i] += r.stage_ms[i];
  }
  set_stage_counters(state, stage, static_cast<double>(state.iterations()));
  state.counters["px_per_s"] = benchmark::Counter(static_cast<double>(p.grey.width) * p.grey.height,
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(p.name);
}

// The first frame of a fresh process, which is what `csgm run` is: every iteration starts this
// program again (kFirstFrameEnv names the configuration), which loads the pair, then times the
// engine's construction and one frame and prints the figures; the iteration time is that time
// (process start and image loading excluded).  Counter pipeline_ms: the frame alone, the total_ms
// that `csgm run` writes to run.json; cpu_ms and page_faults: user + system time and page faults of
// construction and frame (the figures that depend least on the load of the machine).
constexpr const char* kFirstFrameEnv = "CSGM_BENCH_FIRST_FRAME";
bool g_failed = false;  // a benchmark could not run: the program exits non-zero

double cpu_ms() {  // user + system time of this process
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double page_faults() {  // minor + major page faults of this process so far
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_minflt + u.ru_majflt);
}

int first_frame_child(const char* config) {
  const BenchPair& p = pair();
  const csgm::Runtime rt = bench_runtime(config, p);
  const double c0 = cpu_ms(), f0 = page_faults();
  const auto t0 = std::chrono::steady_clock::now();
  auto eng = csgm::make_model_engine(config);
  csgm::FrameResult r = eng->run(p.grey, rt);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.6f %.6f %.0f %.6f", ms, cpu_ms() - c0, page_faults() - f0, r.total_ms);
  for (int i = 0; i < csgm::kNumModelStages; ++i) std::printf(" %.6f", r.stage_ms[i]);
  std::printf("\n");
  return 0;
}

void BM_ModelFirstFrame(benchmark::State& state, const char* config) {
  const BenchPair& p = pair();
  double stage[csgm::kNumModelStages] = {}, pipeline_ms = 0, frame_cpu_ms = 0, faults = 0;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string cmd = std::string(kFirstFrameEnv) + "=" + config + " '" + self + "' 2>/dev/null";
  for (auto _ : state) {
    std::FILE* f = popen(cmd.c_str(), "r");
    constexpr int kFields = 4 + csgm::kNumModelStages;
    double v[kFields] = {};
    int got = 0;
    if (f) {
      while (got < kFields && std::fscanf(f, "%lf", &v[got]) == 1) ++got;
      if (pclose(f) != 0) got = -1;
    }
    if (got != kFields) {
      state.SkipWithError("the first-frame child process failed");
      g_failed = true;
      return;
    }
    state.SetIterationTime(v[0] / 1000.0);
    frame_cpu_ms += v[1];
    faults += v[2];
    pipeline_ms += v[3];
    for (int i = 0; i < csgm::kNumModelStages; ++i) stage[i] += v[4 + i];
  }
  const double n = static_cast<double>(state.iterations());
  set_stage_counters(state, stage, n);
  state.counters["pipeline_ms"] = benchmark::Counter(pipeline_ms / n);
  state.counters["cpu_ms"] = benchmark::Counter(frame_cpu_ms / n);
  state.counters["page_faults"] = benchmark::Counter(faults / n);
  state.SetLabel(p.name);
}

void BM_OpenCV(benchmark::State& state, int mode, int block) {
  const BenchPair& p = pair();
  cv::setNumThreads(1);
  const int nd = p.num_disp;
  cv::Mat l, r, disp;
  // padded on the left so the border band gets output (as csgm compare does)
  cv::copyMakeBorder(p.left_bgr, l, 0, 0, nd, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(p.right_bgr, r, 0, 0, nd, 0, cv::BORDER_REPLICATE);
  const int cn = 3;
  auto sgbm = cv::StereoSGBM::create(0, nd, block, 8 * cn * block * block, 32 * cn * block * block, 1, 0, 10, 100, 2, mode);
  sgbm->compute(l, r, disp);
  for (auto _ : state) {
    sgbm->compute(l, r, disp);
    benchmark::DoNotOptimize(disp.data);
  }
  state.counters["px_per_s"] = benchmark::Counter(static_cast<double>(p.grey.width) * p.grey.height,
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(p.name);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Model, default, "default")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Model, p4, "p4")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ModelFirstFrame, default, "default")->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_ModelNewEngine, default, "default")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OpenCV, HH, cv::StereoSGBM::MODE_HH, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OpenCV, SGBM, cv::StereoSGBM::MODE_SGBM, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OpenCV, 3WAY, cv::StereoSGBM::MODE_SGBM_3WAY, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  if (const char* config = std::getenv(kFirstFrameEnv)) return first_frame_child(config);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return g_failed ? 1 : 0;
}
