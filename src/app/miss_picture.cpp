#include "app/miss_picture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace app {

namespace {

constexpr int kBar = 24;  // the caption's height above the two frames

cv::Mat picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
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
  cv::Mat out(bgr.rows + kBar, 2 * bgr.cols, CV_8UC3, cv::Scalar::all(255));
  bgr.copyTo(out(cv::Rect(0, kBar, bgr.cols, bgr.rows)));
  marked.copyTo(out(cv::Rect(bgr.cols, kBar, bgr.cols, bgr.rows)));
  cv::putText(out, caption, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar::all(0),
              1, cv::LINE_AA);
  return out;
}

std::string png_of(const cv::Mat& out) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", out, png)) throw std::runtime_error("a miss picture cannot be encoded");
  return std::string(png.begin(), png.end());
}

}  // namespace

std::string miss_picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
                         const std::vector<vision::HandObservation>& candidates,
                         const std::string& caption) {
  return png_of(picture(bgr, depth, occluders, candidates, caption));
}

std::string aim_picture(const cv::Mat& bgr, const cv::Mat& depth, const cv::Mat& occluders,
                        const std::vector<vision::HandObservation>& candidates,
                        const vision::HandDetection& d, const vision::PinholeCamera& cam,
                        const Eigen::Vector3d& target, const std::string& caption) {
  cv::Mat out = picture(bgr, depth, occluders, candidates, caption);
  // on both frames: image points, below the caption
  const auto at = [&](const Eigen::Vector3d& p, int half) -> std::optional<cv::Point> {
    const auto q = cam.project(p);
    if (!q) return std::nullopt;
    return cv::Point(static_cast<int>(std::lround(q->x())) + half * bgr.cols,
                     static_cast<int>(std::lround(q->y())) + kBar);
  };
  for (int half = 0; half < 2; ++half) {
    const cv::Rect frame(half * bgr.cols, kBar, bgr.cols, bgr.rows);
    cv::Mat view = out(frame);
    const cv::Point shift(-half * bgr.cols, -kBar);
    if (const auto t = at(target, half))
      cv::circle(view, *t + shift, 7, cv::Scalar(0, 230, 255), 2, cv::LINE_AA);
    if (d.has_ray) {
      const Eigen::Vector3d end =
          d.table_point_W ? *d.table_point_W : Eigen::Vector3d(d.ray_origin_W + 0.5 * d.ray_dir_W);
      const auto a = at(d.ray_origin_W, half), b = at(end, half);
      if (a && b) cv::line(view, *a + shift, *b + shift, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
      if (a) cv::circle(view, *a + shift, 3, cv::Scalar(255, 0, 255), cv::FILLED, cv::LINE_AA);
    }
  }
  return png_of(out);
}

}  // namespace app
