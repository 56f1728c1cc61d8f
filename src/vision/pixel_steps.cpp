// The detector's per-pixel steps (docs/vision.md, "The detector", step 1): the skin test and
// the depth-jump cut, where the depth jumps at an object's outline so that skin on one side
// is not joined to skin on the other.
#include <algorithm>
#include <array>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "vision/detector_model.h"

namespace vision::detail {
namespace {

// One bit for each 24-bit colour (2 MB): skin or not, as OpenCV's 8-bit HSV conversion and
// the hue, saturation and value ranges of skin say. Made once, 256 colours x 256 at a time.
class SkinTable {
 public:
  SkinTable() : bits_(std::size_t{1} << 18) {
    cv::Mat bgr(256, 256, CV_8UC3), hsv, skin, second;
    for (int b = 0; b < 256; ++b) {
      for (int g = 0; g < 256; ++g) {
        auto* p = bgr.ptr<cv::Vec3b>(g);
        for (int r = 0; r < 256; ++r) p[r] = cv::Vec3b(uchar(b), uchar(g), uchar(r));
      }
      cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
      // hue red to orange-yellow (0-28, 168-180 of 180), saturated but not fully (Robin's
      // orange arm is more), from very light to very dark
      cv::inRange(hsv, cv::Scalar(0, 24, 12), cv::Scalar(28, 178, 255), skin);
      cv::inRange(hsv, cv::Scalar(168, 24, 12), cv::Scalar(180, 178, 255), second);
      cv::bitwise_or(skin, second, skin);
      for (int g = 0; g < 256; ++g) {
        const uchar* s = skin.ptr<uchar>(g);
        std::uint64_t* w = &bits_[(std::size_t(b) << 10) | (std::size_t(g) << 2)];
        for (int r = 0; r < 256; ++r)
          if (s[r]) w[r >> 6] |= std::uint64_t{1} << (r & 63);
      }
    }
  }
  bool operator()(const cv::Vec3b& p) const {
    const std::uint32_t i = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
    return (bits_[i >> 6] >> (i & 63)) & 1;
  }

 private:
  std::vector<std::uint64_t> bits_;
};

}  // namespace

void skin_of(const cv::Mat& bgr, const cv::Mat& depth, double max_depth, cv::Mat& out) {
  static const SkinTable skin;  // made on first use, once per process (about 0.1 s)
  // the depth range as cv::inRange takes it for a float image: its bounds as floats
  const float lo = 1e-3f, hi = static_cast<float>(max_depth);
  for (int r = 0; r < bgr.rows; ++r) {
    const cv::Vec3b* p = bgr.ptr<cv::Vec3b>(r);
    const float* z = depth.ptr<float>(r);
    uchar* o = out.ptr<uchar>(r);
    for (int c = 0; c < bgr.cols; ++c) o[c] = z[c] >= lo && z[c] <= hi && skin(p[c]) ? 255 : 0;
  }
}

void depth_cut(const cv::Mat& z, cv::Rect area, int step, cv::Mat& out, std::vector<float>& lo,
               std::vector<float>& hi) {
  const int c0 = std::max(area.x - 1, 0);
  const int w = std::min(area.x + area.width + 1, z.cols) - c0;
  lo.resize(static_cast<std::size_t>(w));
  hi.resize(static_cast<std::size_t>(w));
  for (int i = 0; i < out.rows; ++i) {
    const int r = area.y + i * step;
    // the three rows' min and max in each column (a row outside the image repeats its edge,
    // which leaves the min and max as they are)
    const float* a = z.ptr<float>(std::max(r - 1, 0)) + c0;
    const float* b = z.ptr<float>(r) + c0;
    const float* d = z.ptr<float>(std::min(r + 1, z.rows - 1)) + c0;
    for (int c = 0; c < w; ++c) {
      lo[c] = std::min(std::min(a[c], b[c]), d[c]);
      hi[c] = std::max(std::max(a[c], b[c]), d[c]);
    }
    // then three columns' at each pixel asked for
    uchar* o = out.ptr<uchar>(i);
    for (int j = 0; j < out.cols; ++j) {
      const int c = area.x + j * step - c0, l = std::max(c - 1, 0), h = std::min(c + 1, w - 1);
      const float mn = std::min(std::min(lo[l], lo[c]), lo[h]);
      const float mx = std::max(std::max(hi[l], hi[c]), hi[h]);
      o[j] = mx - mn <= kDepthJump ? 255 : 0;
    }
  }
}

}  // namespace vision::detail
