#include "perception/self_filter.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/sensor_model.h"

namespace perception {

cv::Mat self_filter_mask(const cv::Mat& seen, const cv::Mat& bodies, const cv::Mat& workspace,
                         double margin_m, const SensorSpec& sensor, cv::Mat& occluders) {
  if (seen.type() != CV_32FC1 || bodies.type() != CV_32FC1 || workspace.type() != CV_32FC1 ||
      bodies.size() != seen.size() || workspace.size() != seen.size())
    throw std::invalid_argument("self_filter_mask: depth images (CV_32FC1) of one size expected");
  // its own body is what is seen where its model says it is, at its depth
  cv::Mat behind;
  cv::compare(seen, bodies - 0.02f, behind, cv::CMP_GE);
  cv::Mat mask = (bodies > 0.0f) & behind;
  occluders = cv::Mat::zeros(seen.size(), CV_32FC1);
  bodies.copyTo(occluders, mask);
  // a pixel's worth of margin round the outlines
  cv::dilate(mask, mask, cv::Mat(), cv::Point(-1, -1), 1);
  // the empty workspace: what is seen at (or beyond) its depth
  for (int v = 0; v < mask.rows; ++v) {
    const float* b = workspace.ptr<float>(v);
    const float* z = seen.ptr<float>(v);
    uchar* m = mask.ptr<uchar>(v);
    for (int u = 0; u < mask.cols; ++u) {
      if (b[u] <= 0.0f || z[u] <= 0.0f) continue;
      const double tol = margin_m + 3.0 * axial_sigma_m(sensor, b[u]);
      if (z[u] >= b[u] - tol) m[u] = 255;
    }
  }
  return mask;
}

}  // namespace perception
