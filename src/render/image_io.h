// PNG files of a rendered Frame: RGB as is, depth as 16-bit millimetres (0 = nothing drawn,
// 65535 = at or beyond 65.535 m), instance ids as a colour map (0 black, each id its own hue).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "render/renderer.h"

namespace render {

cv::Mat depth_to_mm16(const cv::Mat& depth_m);
cv::Mat ids_to_colour(const cv::Mat& ids);
// writes <stem>_rgb.png, <stem>_depth.png and <stem>_ids.png; throws RenderError naming the file
void write_frame(const Frame& f, const std::string& stem);
void write_png(const cv::Mat& image, const std::string& file);

}  // namespace render
