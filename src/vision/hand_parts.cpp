// The hand's parts at full resolution (docs/vision.md, "The detector", step 3): a finger that
// the depth cut split from the palm, and dilations that stay inside the candidate's box.
#include <opencv2/imgproc.hpp>

#include "vision/detector_model.h"

namespace vision::detail {

// (both declared, with what they do, in detector_model.h)
void dilate_in(const cv::Mat& src, cv::Mat& dst, const cv::Mat& kernel) {
  cv::dilate(src, dst, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT | cv::BORDER_ISOLATED);
}

bool add_fingers(const cv::Mat& labels, const cv::Mat& stats, int blob, const cv::Mat& grown,
                 double max_pixels, cv::Mat& seed, std::vector<int>& touched) {
  touched.assign(static_cast<std::size_t>(stats.rows), 0);
  // only where `grown` is, and then only in the boxes of the parts it touches: the box is the
  // candidate's grown by a finger's length, and most of it is neither
  const cv::Rect in = cv::boundingRect(grown);
  cv::Rect parts;
  for (int r = in.y; r < in.y + in.height; ++r) {
    const int* l = labels.ptr<int>(r);
    const uchar* g = grown.ptr<uchar>(r);
    for (int c = in.x; c < in.x + in.width; ++c) {
      const int j = l[c];
      if (!g[c] || j == 0 || j == blob || touched[static_cast<std::size_t>(j)]) continue;
      if (stats.at<int>(j, cv::CC_STAT_AREA) > max_pixels) continue;
      touched[static_cast<std::size_t>(j)] = 1;
      parts |= part_box(stats, j);
    }
  }
  if (parts.empty()) return false;
  for (int r = parts.y; r < parts.y + parts.height; ++r) {
    const int* l = labels.ptr<int>(r);
    uchar* m = seed.ptr<uchar>(r);
    for (int c = parts.x; c < parts.x + parts.width; ++c)
      if (touched[static_cast<std::size_t>(l[c])]) m[c] = 255;
  }
  return true;
}

void add_voted(const cv::Mat& labels, const std::vector<int>& votes, cv::Mat& seed) {
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    uchar* m = seed.ptr<uchar>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (l[c] > 0 && votes[static_cast<std::size_t>(l[c])] > 0) m[c] = 255;
  }
}

}  // namespace vision::detail
