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

// Skin or not, as OpenCV's 8-bit BGR to HSV conversion (hue 0-180) and the hue, saturation
// and value ranges of skin say: the conversion worked out as cv::cvtColor works it out, in 12-bit
// fixed point with its two tables of reciprocals (VisionPixelSteps.EveryColourIsSkinExactlyWhen
// ItsHsvIsInSkinsRanges checks every colour against cv::cvtColor and cv::inRange). It was a
// table of every colour's answer (2 MB) until 24 December: the frame's colours read it all
// over, out of the caches, and the reads were a quarter of the skin test's time.
class SkinTest {
 public:
  SkinTest() {
    for (int i = 1; i < 256; ++i) {
      sdiv_[i] = cv::saturate_cast<int>((255 << kShift) / (1.0 * i));
      hdiv_[i] = cv::saturate_cast<int>((180 << kShift) / (6.0 * i));
    }
  }
  bool operator()(const cv::Vec3b& p) const {
    const int b = p[0], g = p[1], r = p[2];
    const int v = std::max(std::max(b, g), r);
    // skin's hues (0-28, 168-180) are those OpenCV works out from red as the largest: with
    // green or blue larger, the hue is 30 to 150, and only a clipped near white is skin
    if (r < v && v < 245) return false;
    const int vmin = std::min(std::min(b, g), r);
    const int diff = v - vmin;
    const int s = (diff * sdiv_[v] + (1 << (kShift - 1))) >> kShift;
    // a pixel the sensor clipped to near white has lost its colour: it may be skin
    if (s <= 23) return v >= 245;
    // hue red to orange-yellow (0-28, 168-180 of 180), saturated but not fully (Robin's
    // orange arm is more), from very light to very dark
    if (s > 178 || v < 12) return false;
    int h = v == r ? g - b : v == g ? b - r + 2 * diff : r - g + 4 * diff;
    h = (h * hdiv_[diff] + (1 << (kShift - 1))) >> kShift;
    if (h < 0) h += 180;
    return h <= 28 || (h >= 168 && h <= 180);
  }

 private:
  static constexpr int kShift = 12;
  int sdiv_[256] = {0}, hdiv_[256] = {0};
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
  static const SkinTest is_skin;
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
  constexpr float kNone = std::numeric_limits<float>::max();
  for (int i = 0; i < rows; ++i) {
    const int r = area.y + i * step;
    // the three rows' depth min and max in a column (a row outside the image repeats its
    // edge, which leaves the min and max as they are). A pixel without depth (0: the sensor
    // lost it, or the robot blanked it as its workspace) is no depth jump: it is left out of
    // the min, as it cannot raise the max. The sensor loses many of the pixels at a depth
    // edge, and a palm seen edge on is all edge: cut round each lost pixel, it fell apart
    // into crumbs smaller than a hand (VisionDetector.AGiveMePalmSeenEdgeOnWithItsEdgeDepthsLostIsRead)
    const float* a = z.ptr<float>(std::max(r - 1, 0)) + c0;
    const float* b = z.ptr<float>(r) + c0;
    const float* d = z.ptr<float>(std::min(r + 1, z.rows - 1)) + c0;
    // columns' min and max are worked out only round skin pixels, the first time one needs
    // them: the columns up to `upto` (of the row's) are done, and the pixels come left to
    // right, so a column a later pixel needs that is not beyond `upto` is done too
    int upto = -1;
    const cv::Vec3b* colour = bgr.ptr<cv::Vec3b>(r);
    uchar* cut = out.cut->ptr<uchar>(i);
    uchar* skin = out.skin ? out.skin->ptr<uchar>(i) : nullptr;
    float* zs = out.z ? out.z->ptr<float>(i) : nullptr;
    for (int j = 0; j < cols; ++j) {
      const int x = area.x + j * step;
      const float zx = b[x - c0];
      bool s = false;
      if (zx >= near && zx <= far) {
        cv::Vec3b px = colour[x];
        if (out.balanced)
          px = cv::Vec3b(out.balance[0][px[0]], out.balance[1][px[1]], out.balance[2][px[2]]);
        s = is_skin(px);
      }
      if (skin) skin[j] = s ? 255 : 0;
      if (zs) zs[j] = zx;
      if (!s) {
        cut[j] = 0;
        continue;
      }
      // then three columns' at the pixel: the depth-jump cut
      const int c = x - c0, l = std::max(c - 1, 0), h = std::min(c + 1, w - 1);
      for (int q = std::max(upto + 1, l); q <= h; ++q) {
        lo[q] = std::min(std::min(a[q] >= near ? a[q] : kNone, b[q] >= near ? b[q] : kNone),
                         d[q] >= near ? d[q] : kNone);
        hi[q] = std::max(std::max(a[q], b[q]), d[q]);
      }
      upto = std::max(upto, h);
      const float mn = std::min(std::min(lo[l], lo[c]), lo[h]);
      const float mx = std::max(std::max(hi[l], hi[c]), hi[h]);
      cut[j] = mx - mn <= kDepthJump ? 255 : 0;
    }
  }
}

}  // namespace vision::detail
