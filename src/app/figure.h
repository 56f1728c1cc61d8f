// figure4.png: the paper's figure 4 from a sweep's summary, drawn with OpenCV.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace app {

// one (method, detection rate) cell of a sweep
struct SummaryRow {
  std::string method;
  double detection_rate = 0.0;  // kMeasured (sweep.h) in a noise-scale grid
  double noise_scale = -1.0;    // the head camera's noise scale; < 0 in a rate grid
  // the detection rate the episodes measured (detection_rate_measured), mean and sd
  double measured_mean = 0.0, measured_sd = 0.0;
  int episodes = 0;
  int completed = 0;
  double gestures_mean = 0.0, gestures_sd = 0.0;
  double actions_mean = 0.0, actions_sd = 0.0;
  double ie_mean = 0.0, nt_mean = 0.0, rad_mean = 0.0;
};

// Two panels side by side, as in the paper's figure 4: the number of user gestures (left)
// and of robot actions (right) against the detection rate d, one coloured line per method
// with mean markers and +-1 sd error bars, axes with ticks and labels, and a legend.
// Methods keep the order of their first appearance in `rows`. Returns false (and writes
// nothing) when the image cannot be written.
// The x-axis is each row's detection_rate, labelled `x_label`.
bool write_figure4(const std::string& path, const std::vector<SummaryRow>& rows,
                   const std::string& x_label = "detection rate d");

// writes `image` as PNG to `path`, whatever the name ends with (outputs are written to
// temporary names first); false when it cannot
bool write_png_as(const cv::Mat& image, const std::string& path);

}  // namespace app
