// The gesture detector's time per 640x480 head-camera frame (segmentation, features, the
// classifier and the pointing ray), over held-out frames of each gesture.
//
// BM_VisionDetectFreshFrames measures what `pilsim eval-detector` and the loop pay: every
// iteration reads a fresh frame from its PNG files on disk with cv::imread, as eval-detector
// reads a dataset (the loop gets a fresh frame from the renderer), runs the detector and
// frees the frame, so the detector runs against a heap that other allocations come and go
// in. Only the detect() call is timed (manual time), as eval-detector times it.
// BM_VisionDetectSameFrames runs the detector over frames kept in memory. The frames are
// rendered in a child process: this benchmark once rendered them in its own process, and the
// renderer's and the world's allocations above the detector's on the heap kept glibc from
// trimming it between frames, which hid what eval-detector paid (4 ms against 35 ms).
// Run the vision benchmarks alone (other benchmarks before them change the heap):
//   build/pilsim_bench --benchmark_filter=Vision --benchmark_repetitions=10
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/dataset_cmd.h"
#include "app/factory.h"
#include "render/image_io.h"

namespace {

// the frames, rendered in a child process and written as a dataset holds them, so that this
// process's heap holds no renderer, GL driver or simulated world: as in eval-detector, what
// lives on the heap between frames is the detector and the frame being read
struct Frames {
  std::vector<cv::Mat> rgb, depth;
  std::vector<std::string> rgb_png, depth_png;
  std::vector<vision::PinholeCamera> cams;
  std::filesystem::path dir;
  vision::GestureDetector det;
  static constexpr int kFrames = 12;

  Frames()
      : dir(std::filesystem::temp_directory_path() /
            ("pilsim_vision_bench_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
    const std::filesystem::path cam_file = dir / "cameras.txt";
    const pid_t child = ::fork();
    if (child == 0) {
      int status = 1;
      try {
        app::GestureScene scene{app::Scenario{}};
        std::ofstream out(cam_file);
        out.precision(17);
        for (int i = 0; i < kFrames; ++i) {
          const auto s = scene.sample(77, i, perception::Split::held_out);
          const vision::PinholeCamera c = perception::pinhole(s.view.camera);
          cv::imwrite((dir / (std::to_string(i) + "_rgb.png")).string(), s.view.frame.rgb);
          cv::imwrite((dir / (std::to_string(i) + "_depth.png")).string(),
                      render::depth_to_mm16(s.view.frame.depth));
          out << c.fx << " " << c.fy << " " << c.cx << " " << c.cy;
          for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) out << " " << c.X_WC.matrix()(r, k);
          out << "\n";
        }
        status = out ? 0 : 1;
      } catch (const std::exception& e) {
        std::cerr << "vision bench: " << e.what() << "\n";
      }
      ::_exit(status);
    }
    int status = 1;
    ::waitpid(child, &status, 0);
    if (child < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("vision bench: rendering the frames failed");
    std::ifstream in(cam_file);
    for (int i = 0; i < kFrames; ++i) {
      vision::PinholeCamera c;
      in >> c.fx >> c.fy >> c.cx >> c.cy;
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) in >> c.X_WC.matrix()(r, k);
      cams.push_back(c);
      rgb_png.push_back((dir / (std::to_string(i) + "_rgb.png")).string());
      depth_png.push_back((dir / (std::to_string(i) + "_depth.png")).string());
      rgb.push_back(cv::imread(rgb_png.back(), cv::IMREAD_COLOR));
      depth.push_back(cv::imread(depth_png.back(), cv::IMREAD_UNCHANGED));
    }
    det = vision::GestureDetector::load(app::default_detector_model());
  }
  ~Frames() { std::filesystem::remove_all(dir); }
};

Frames& frames() {
  static Frames f;
  return f;
}

double p95(const std::vector<double>& v) {
  std::vector<double> s(v);
  std::sort(s.begin(), s.end());
  return s[static_cast<std::size_t>(0.95 * static_cast<double>(s.size() - 1))];
}

void BM_VisionDetectFreshFrames(benchmark::State& state) {
  Frames& f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    // a fresh frame, read as eval-detector reads it, freed after detection
    const cv::Mat rgb = cv::imread(f.rgb_png[i], cv::IMREAD_COLOR);
    const cv::Mat depth = cv::imread(f.depth_png[i], cv::IMREAD_UNCHANGED);
    const auto t0 = std::chrono::steady_clock::now();
    const vision::HandDetection d = f.det.detect(rgb, depth, f.cams[i]);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(d.confidence);
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    i = (i + 1) % f.rgb.size();
  }
}
BENCHMARK(BM_VisionDetectFreshFrames)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->ComputeStatistics("p95", p95);

void BM_VisionDetectSameFrames(benchmark::State& state) {
  Frames& f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const vision::HandDetection d = f.det.detect(f.rgb[i], f.depth[i], f.cams[i]);
    benchmark::DoNotOptimize(d.confidence);
    i = (i + 1) % f.rgb.size();
  }
}
BENCHMARK(BM_VisionDetectSameFrames)->Unit(benchmark::kMillisecond)->ComputeStatistics("p95", p95);

}  // namespace
