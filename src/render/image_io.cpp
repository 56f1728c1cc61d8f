#include "render/image_io.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace render {

cv::Mat depth_to_mm16(const cv::Mat& depth_m) {
  cv::Mat out(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r)
    for (int c = 0; c < depth_m.cols; ++c) {
      const double mm = std::round(depth_m.at<float>(r, c) * 1000.0);
      out.at<uint16_t>(r, c) = static_cast<uint16_t>(mm <= 0 ? 0 : (mm > 65535 ? 65535 : mm));
    }
  return out;
}

cv::Mat ids_to_colour(const cv::Mat& ids) {
  cv::Mat out(ids.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < ids.rows; ++r)
    for (int c = 0; c < ids.cols; ++c) {
      const auto id = static_cast<uint32_t>(ids.at<int32_t>(r, c));
      if (id == 0) continue;
      // a golden-ratio walk round the hue circle: neighbouring ids look different
      const double h = std::fmod(id * 0.618033988749895, 1.0) * 6.0;
      const double s = 0.75, v = 0.55 + 0.45 * ((id % 3) / 2.0);
      const int i = static_cast<int>(h);
      const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
      double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
      const double* x = rgb[i % 6];
      out.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(x[2] * 255),
                                          static_cast<uchar>(x[1] * 255),
                                          static_cast<uchar>(x[0] * 255));
    }
  return out;
}

void write_png(const cv::Mat& image, const std::string& file) {
  bool ok = false;
  try {
    ok = cv::imwrite(file, image);
  } catch (const cv::Exception& e) {
    throw RenderError(file + ": cannot write the image (" + e.what() + ")");
  }
  if (!ok) throw RenderError(file + ": cannot write the image");
}

void write_frame(const Frame& f, const std::string& stem) {
  write_png(f.rgb, stem + "_rgb.png");
  write_png(depth_to_mm16(f.depth), stem + "_depth.png");
  write_png(ids_to_colour(f.ids), stem + "_ids.png");
}

}  // namespace render
