// The detector's per-pixel steps (docs/vision.md, "The detector", step 1): the frame's white
// balance on the robot's workspace; the skin test and the depth-jump cut, where the depth
// jumps at an object's outline so that skin on one side is not joined to skin on the other,
// in one pass over the pixels asked for, since the frame is larger than the caches and each
// pass over it is paid in memory reads.
#include <algorithm>
#include <cstdint>
#include <limits>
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
      // a pixel the sensor clipped to near white has lost its colour: it may be skin
      cv::inRange(hsv, cv::Scalar(0, 0, 245), cv::Scalar(180, 23, 255), second);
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

bool white_balance(const cv::Mat& bgr, const cv::Mat& z, const cv::Mat& occ, PixelSteps& out) {
  out.balanced = false;
  // every 4th pixel of every 4th row: 19200 of a 640x480 frame
  constexpr int kStride = 4;
  double sum[3] = {0, 0, 0};
  int n = 0, seen = 0;
  for (int r = kStride / 2; r < bgr.rows; r += kStride) {
    const cv::Vec3b* c = bgr.ptr<cv::Vec3b>(r);
    const float* zr = z.ptr<float>(r);
    const float* o = occ.empty() ? nullptr : occ.ptr<float>(r);
    for (int x = kStride / 2; x < bgr.cols; x += kStride, ++seen) {
      if (zr[x] != 0.0f || (o && o[x] > 0.0f)) continue;
      for (int k = 0; k < 3; ++k) sum[k] += c[x][k];
      ++n;
    }
  }
  if (n == 0 || n * 10 < seen) return false;
  const double grey = (sum[0] + sum[1] + sum[2]) / 3.0;
  for (int k = 0; k < 3; ++k) {
    const double gain = std::clamp(grey / std::max(sum[k], 1.0), 0.5, 2.0);
    for (int v = 0; v < 256; ++v)
      out.balance[k][v] = cv::saturate_cast<uchar>(v * gain);
  }
  out.balanced = true;
  return true;
}

void skin_and_cut(const cv::Mat& bgr, const cv::Mat& z, double max_depth, cv::Rect area,
                  int step, PixelSteps& out) {
  static const SkinTable is_skin;  // made on first use, once per process (60 ms)
  const int rows = (area.height + step - 1) / step, cols = (area.width + step - 1) / step;
  CV_Assert(out.cut && out.cut->rows == rows && out.cut->cols == cols);
  // the depth range as cv::inRange takes it for a float image: its bounds as floats
  const float near = 1e-3f, far = static_cast<float>(max_depth);
  const int c0 = std::max(area.x - 1, 0);
  const int w = std::min(area.x + area.width + 1, z.cols) - c0;
  out.lo.resize(static_cast<std::size_t>(w));
  out.hi.resize(static_cast<std::size_t>(w));
  float* lo = out.lo.data();
  float* hi = out.hi.data();
  for (int i = 0; i < rows; ++i) {
    const int r = area.y + i * step;
    // the three rows' depth min and max in each column (a row outside the image repeats its
    // edge, which leaves the min and max as they are). A pixel without depth (0: the sensor
    // lost it, or the robot blanked it as its workspace) is no depth jump: it is left out of
    // the min, as it cannot raise the max. The sensor loses many of the pixels at a depth
    // edge, and a palm seen edge on is all edge: cut round each lost pixel, it fell apart
    // into crumbs smaller than a hand (VisionDetector.AGiveMePalmSeenEdgeOnWithItsEdgeDepthsLostIsRead)
    const float* a = z.ptr<float>(std::max(r - 1, 0)) + c0;
    const float* b = z.ptr<float>(r) + c0;
    const float* d = z.ptr<float>(std::min(r + 1, z.rows - 1)) + c0;
    constexpr float kNone = std::numeric_limits<float>::max();
    for (int c = 0; c < w; ++c) {
      lo[c] = std::min(std::min(a[c] >= near ? a[c] : kNone, b[c] >= near ? b[c] : kNone),
                       d[c] >= near ? d[c] : kNone);
      hi[c] = std::max(std::max(a[c], b[c]), d[c]);
    }
    const cv::Vec3b* colour = bgr.ptr<cv::Vec3b>(r);
    uchar* cut = out.cut->ptr<uchar>(i);
    uchar* skin = out.skin ? out.skin->ptr<uchar>(i) : nullptr;
    float* zs = out.z ? out.z->ptr<float>(i) : nullptr;
    for (int j = 0; j < cols; ++j) {
      const int x = area.x + j * step;
      const float zx = b[x - c0];
      cv::Vec3b px = colour[x];
      if (out.balanced)
        px = cv::Vec3b(out.balance[0][px[0]], out.balance[1][px[1]], out.balance[2][px[2]]);
      const bool s = zx >= near && zx <= far && is_skin(px);
      if (skin) skin[j] = s ? 255 : 0;
      if (zs) zs[j] = zx;
      // then three columns' at the pixel: the depth-jump cut
      const int c = x - c0, l = std::max(c - 1, 0), h = std::min(c + 1, w - 1);
      const float mn = std::min(std::min(lo[l], lo[c]), lo[h]);
      const float mx = std::max(std::max(hi[l], hi[c]), hi[h]);
      cut[j] = s && mx - mn <= kDepthJump ? 255 : 0;
    }
  }
}

}  // namespace vision::detail
