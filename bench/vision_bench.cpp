// The gesture detector's time per 640x480 head-camera frame (segmentation, features, the
// classifier and the pointing ray), over one held-out frame of each gesture. Google Benchmark
// reports the mean; the median and the 95th percentile come from the repetitions:
//   build/pilsim_bench --benchmark_filter=Vision --benchmark_repetitions=30
//     --benchmark_report_aggregates_only=false
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "app/dataset_cmd.h"
#include "app/factory.h"
#include "render/image_io.h"

namespace {

struct Frames {
  std::vector<cv::Mat> rgb, depth;
  std::vector<vision::PinholeCamera> cams;
  vision::GestureDetector det;
  Frames() : det(vision::GestureDetector::load(app::default_detector_model())) {
    app::GestureScene scene{app::Scenario{}};
    for (int i = 0; i < 6; ++i) {
      const auto s = scene.sample(77, i, perception::Split::held_out);
      rgb.push_back(s.view.frame.rgb);
      depth.push_back(render::depth_to_mm16(s.view.frame.depth));
      cams.push_back(perception::pinhole(s.view.camera));
    }
  }
};

Frames& frames() {
  static Frames f;
  return f;
}

void BM_VisionDetect640x480(benchmark::State& state) {
  Frames& f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const vision::HandDetection d = f.det.detect(f.rgb[i], f.depth[i], f.cams[i]);
    benchmark::DoNotOptimize(d.confidence);
    i = (i + 1) % f.rgb.size();
  }
}
BENCHMARK(BM_VisionDetect640x480)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("p95", [](const std::vector<double>& v) {
      std::vector<double> s(v);
      std::sort(s.begin(), s.end());
      return s[static_cast<std::size_t>(0.95 * static_cast<double>(s.size() - 1))];
    });

}  // namespace
