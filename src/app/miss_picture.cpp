#include "app/miss_picture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace app {

std::string miss_picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
                         const std::vector<vision::HandObservation>& candidates,
                         const std::string& caption) {
  cv::Mat marked = bgr.clone();
  // what has no depth, at a third of its brightness
  const cv::Mat none = depth <= 0.0f;
  cv::Mat dark;
  cv::multiply(bgr, cv::Scalar::all(1.0 / 3.0), dark);
  dark.copyTo(marked, none);
  const cv::Scalar tint[3] = {{0, 220, 0}, {230, 80, 0}, {0, 0, 230}};
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const cv::Mat& m = candidates[k].mask;
    if (m.empty()) continue;
    cv::Mat mixed;
    cv::addWeighted(bgr, 0.45, cv::Mat(bgr.size(), bgr.type(), tint[k % 3]), 0.55, 0.0, mixed);
    mixed.copyTo(marked, m);
    cv::rectangle(marked, candidates[k].box, tint[k % 3], 1);
    cv::putText(marked, std::to_string(k + 1), candidates[k].box.tl() + cv::Point(2, -3),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, tint[k % 3], 1, cv::LINE_AA);
  }
  if (!occluders.empty()) {
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(occluders > 0.0f, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(marked, outline, -1, cv::Scalar(255, 255, 0), 1);
  }
  const int bar = 24;
  cv::Mat out(bgr.rows + bar, 2 * bgr.cols, CV_8UC3, cv::Scalar::all(255));
  bgr.copyTo(out(cv::Rect(0, bar, bgr.cols, bgr.rows)));
  marked.copyTo(out(cv::Rect(bgr.cols, bar, bgr.cols, bgr.rows)));
  cv::putText(out, caption, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar::all(0),
              1, cv::LINE_AA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", out, png)) throw std::runtime_error("a miss picture cannot be encoded");
  return std::string(png.begin(), png.end());
}

}  // namespace app
