// The detector's occluders (docs/vision.md, "The detector", step 3): where a body the robot
// knows (its arm, the leg it holds) lies in front of a hand, the hand's pieces either side of
// it are joined across it, and the pixels it hides between them are completed.
#include <opencv2/imgproc.hpp>

#include "vision/detector_model.h"

namespace vision::detail {

// (both declared, with what they do, in detector_model.h)
bool hidden_in_front(const cv::Mat& occ, cv::Rect roi, double z_hand, cv::Mat& bridge) {
  if (occ.empty()) return false;
  const float lim = static_cast<float>(z_hand - kInFront);
  bool any = false;
  for (int r = 0; r < roi.height; ++r) {
    const float* o = occ.ptr<float>(roi.y + r) + roi.x;
    uchar* b = bridge.ptr<uchar>(r);
    for (int c = 0; c < roi.width; ++c) {
      b[c] = o[c] > 0.0f && o[c] < lim ? 255 : 0;
      any = any || b[c];
    }
  }
  if (any) cv::dilate(bridge, bridge, cv::Mat::ones(5, 5, CV_8U));
  return any;
}

int complete_hidden(cv::Mat& mask, cv::Mat& hidden, const cv::Mat& z, cv::Mat& zf) {
  const int rows = mask.rows, cols = mask.cols;
  // one line (a column when `down`): i along it
  auto line = [&](int n, int count, bool down) {
    auto m = [&](int i) -> uchar { return down ? mask.at<uchar>(i, n) : mask.at<uchar>(n, i); };
    auto h = [&](int i) -> uchar& { return down ? hidden.at<uchar>(i, n) : hidden.at<uchar>(n, i); };
    auto d = [&](int i) -> float { return down ? z.at<float>(i, n) : z.at<float>(n, i); };
    auto f = [&](int i) -> float& { return down ? zf.at<float>(i, n) : zf.at<float>(n, i); };
    int last = -1;  // the last hand pixel
    bool run_ok = true, run_hidden = false;
    for (int i = 0; i < count; ++i) {
      if (m(i)) {
        if (last >= 0 && i > last + 1 && run_ok && run_hidden) {
          const float a = d(last), b = d(i);
          for (int j = last + 1; j < i; ++j) {
            const float t = static_cast<float>(j - last) / static_cast<float>(i - last);
            f(j) = a + t * (b - a);
            h(j) = 128;
          }
        }
        last = i;
        run_ok = true;
        run_hidden = false;
        continue;
      }
      if (h(i)) run_hidden = true;
      else if (d(i) > 0.0f) run_ok = false;
    }
  };
  for (int c = 0; c < cols; ++c) line(c, rows, true);
  for (int r = 0; r < rows; ++r) line(r, cols, false);
  int added = 0;
  for (int r = 0; r < rows; ++r) {
    uchar* mr = mask.ptr<uchar>(r);
    const uchar* hr = hidden.ptr<uchar>(r);
    for (int c = 0; c < cols; ++c)
      if (hr[c] == 128 && !mr[c]) mr[c] = 255, ++added;
  }
  return added;
}

}  // namespace vision::detail
