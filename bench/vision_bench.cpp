// The gesture detector's time per 640x480 head-camera frame (segmentation, features, the
// classifier and the pointing ray), over held-out frames of each gesture.
//
// BM_VisionDetectFreshFrames measures what `pilsim eval-detector` and the loop pay: every
// iteration reads a fresh frame from its PNG files on disk with cv::imread, as eval-detector
// reads a dataset (the loop gets a fresh frame from the renderer), runs the detector and
// frees the frame, so the detector runs against a heap that other allocations come and go
// in. Only the detect() call is timed (manual time), as eval-detector times it.
// BM_VisionDetectSameFrames runs the detector over frames kept in memory. The frames are
// rendered by `pilsim dataset` in a process of its own (not a fork of this one, which hung
// after the render benchmarks had started the GL driver's threads): this benchmark once
// rendered them in its own process, and the renderer's and the world's allocations above the detector's on the heap kept glibc from
// trimming it between frames, which hid what eval-detector paid (4 ms against 35 ms).
// Both report the median and 95th percentile per frame (frame_median_ms, frame_p95_ms), the
// figures eval-detector prints, beside Google Benchmark's mean. PILSIM_BENCH_DATASET=DIR runs
// them over a dataset that `pilsim dataset` wrote (the frames eval-detector reads) instead.
// Run the vision benchmarks alone (other benchmarks before them change the heap):
//   build/pilsim_bench --benchmark_filter=Vision --benchmark_repetitions=10
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/dataset_cmd.h"
#include "app/factory.h"
#include "render/image_io.h"
#include "vision/detector_model.h"

namespace {

// the frames, rendered by another process and written as a dataset holds them, so that this
// process's heap holds no renderer, GL driver or simulated world: as in eval-detector, what
// lives on the heap between frames is the detector and the frame being read
struct Frames {
  std::vector<cv::Mat> rgb, depth;
  std::vector<std::string> rgb_png, depth_png;
  std::vector<vision::PinholeCamera> cams;
  std::filesystem::path dir;
  vision::GestureDetector det;
  static constexpr int kFrames = 12;

  bool own_dir = true;

  Frames()
      : dir(std::filesystem::temp_directory_path() /
            ("pilsim_vision_bench_" + std::to_string(::getpid()))) {
    if (const char* ds = std::getenv("PILSIM_BENCH_DATASET"); ds && *ds) {
      read_dataset(ds);
    } else {
      render_frames();
    }
    for (std::size_t i = 0; i < rgb_png.size(); ++i) {
      rgb.push_back(cv::imread(rgb_png[i], cv::IMREAD_COLOR));
      depth.push_back(cv::imread(depth_png[i], cv::IMREAD_UNCHANGED));
      if (rgb.back().empty() || depth.back().empty())
        throw std::runtime_error("vision bench: cannot read " + rgb_png[i]);
    }
    det = vision::GestureDetector::load(app::default_detector_model());
  }

  // the frames and cameras of a dataset folder (dataset.json, labels.jsonl, ID_{rgb,depth}.png)
  void read_dataset(const std::filesystem::path& ds) {
    own_dir = false;
    std::ifstream m(ds / "dataset.json");
    const nlohmann::json meta = nlohmann::json::parse(m);
    std::ifstream labels(ds / "labels.jsonl");
    for (std::string line; std::getline(labels, line);) {
      if (line.empty()) continue;
      const nlohmann::json j = nlohmann::json::parse(line);
      vision::PinholeCamera c;
      c.fx = meta.at("fx");
      c.fy = meta.at("fy");
      c.cx = meta.at("cx");
      c.cy = meta.at("cy");
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) c.X_WC.matrix()(r, k) = j.at("X_WC").at(4 * r + k);
      cams.push_back(c);
      const std::string id = j.at("id");
      rgb_png.push_back((ds / (id + "_rgb.png")).string());
      depth_png.push_back((ds / (id + "_depth.png")).string());
    }
  }

  // `pilsim dataset` (beside this program) renders them: a new process (fork and exec), not
  // a fork of this one, whose GL driver threads (when the render benchmarks ran first) a
  // forked child would inherit stopped, holding their locks
  void render_frames() {
    const std::filesystem::path pilsim =
        std::filesystem::read_symlink("/proc/self/exe").parent_path() / "pilsim";
    const std::string out = dir.string(), n = std::to_string(kFrames);
    std::vector<std::string> args{pilsim.string(), "dataset",  "--out",    out,  "--n", n,
                                  "--seed",        "77",       "--split", "held_out", "-q"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t child = -1;
    if (::posix_spawn(&child, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("vision bench: cannot start " + pilsim.string());
    int status = 1;
    ::waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("vision bench: " + pilsim.string() + " dataset failed");
    read_dataset(dir);
    own_dir = true;
  }
  ~Frames() {
    if (own_dir) std::filesystem::remove_all(dir);
  }
};

Frames& frames() {
  static Frames f;
  return f;
}

// the median and 95th percentile of the per-frame times, as eval-detector reports them
void report_per_frame(benchmark::State& state, std::vector<double>& ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["frame_median_ms"] = ms[ms.size() / 2];
  state.counters["frame_p95_ms"] = ms[static_cast<std::size_t>(0.95 * double(ms.size() - 1))];
}

double p95(const std::vector<double>& v) {
  std::vector<double> s(v);
  std::sort(s.begin(), s.end());
  return s[static_cast<std::size_t>(0.95 * static_cast<double>(s.size() - 1))];
}

void BM_VisionDetectFreshFrames(benchmark::State& state) {
  Frames& f = frames();
  std::size_t i = 0;
  std::vector<double> ms;
  ms.reserve(1 << 16);
  for (auto _ : state) {
    // a fresh frame, read as eval-detector reads it, freed after detection
    const cv::Mat rgb = cv::imread(f.rgb_png[i], cv::IMREAD_COLOR);
    const cv::Mat depth = cv::imread(f.depth_png[i], cv::IMREAD_UNCHANGED);
    const auto t0 = std::chrono::steady_clock::now();
    const vision::HandDetection d = f.det.detect(rgb, depth, f.cams[i]);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(d.confidence);
    const double secs = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(secs);
    if (ms.size() < ms.capacity()) ms.push_back(1e3 * secs);
    i = (i + 1) % f.rgb.size();
  }
  report_per_frame(state, ms);
}
BENCHMARK(BM_VisionDetectFreshFrames)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->ComputeStatistics("p95", p95);

void BM_VisionDetectSameFrames(benchmark::State& state) {
  Frames& f = frames();
  std::size_t i = 0;
  std::vector<double> ms;
  ms.reserve(1 << 16);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const vision::HandDetection d = f.det.detect(f.rgb[i], f.depth[i], f.cams[i]);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(d.confidence);
    if (ms.size() < ms.capacity())
      ms.push_back(1e3 * std::chrono::duration<double>(t1 - t0).count());
    i = (i + 1) % f.rgb.size();
  }
  report_per_frame(state, ms);
}
BENCHMARK(BM_VisionDetectSameFrames)->Unit(benchmark::kMillisecond)->ComputeStatistics("p95", p95);

// The detector's connected parts (parts_of) against the OpenCV call it replaced, on a 250x250
// mask like a hand's box: a hand-sized ellipse and 200 crumbs. Arg 0: OpenCV's
// connectedComponentsWithStats at its default threads; 1: the same at one thread; 2: parts_of.
void BM_VisionComponents(benchmark::State& state) {
  cv::Mat m(250, 250, CV_8UC1, cv::Scalar(0)), labels, stats, centroids;
  cv::ellipse(m, {125, 125}, {83, 83}, 0, 0, 360, 255, cv::FILLED);
  cv::RNG rng(1);
  for (int i = 0; i < 200; ++i) m.at<uchar>(rng.uniform(0, 250), rng.uniform(0, 250)) = 255;
  const int threads = cv::getNumThreads();
  if (state.range(0) == 1) cv::setNumThreads(1);
  for (auto _ : state) {
    const int n = state.range(0) == 2
                      ? vision::detail::parts_of(m, labels, stats, centroids)
                      : cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
    benchmark::DoNotOptimize(n);
  }
  cv::setNumThreads(threads);
}
BENCHMARK(BM_VisionComponents)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
