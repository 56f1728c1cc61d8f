#include "app/noise_sweep.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "app/json_reader.h"
#include "app/plot.h"

namespace app {

std::string noise_sweep_png(const std::vector<SweepPoint>& points, const std::string& set) {
  using namespace plot;
  const int legend_w = 150;
  cv::Mat img(kTop + kPlotH + kBottom, kLeft + kPlotW + kLegendGap + legend_w + kMargin, CV_8UC3,
              kWhite);
  Axes ax;
  ax.box = cv::Rect(kLeft, kTop, kPlotW, kPlotH);
  double hi = 0;
  for (const SweepPoint& p : points) hi = std::max(hi, p.scale);
  ax.x_lo = 0.0;
  ax.x_hi = hi > 0 ? hi : 1.0;
  ax.y_hi = 100.0;
  draw_axes(img, ax, nice_step(ax.x_hi, 6), 10.0, "Detector accuracy, " + set + " set",
            "detected as shown (%)", "sensor noise scale (0 ideal, 1 default sensor)");
  std::vector<std::string> names;
  for (int g = 0; g <= vision::kGestures; ++g) {
    const bool all = g == vision::kGestures;
    names.push_back(all ? "all" : vision::gesture_name(g));
    const cv::Scalar& colour = kPalette[all ? kPaletteSize - 1 : g];
    std::vector<cv::Point> pts;
    for (const SweepPoint& p : points)
      pts.push_back(ax.to_px(p.scale, 100.0 * (all ? p.overall : p.per_class[g]), 0));
    for (std::size_t i = 1; i < pts.size(); ++i)
      cv::line(img, pts[i - 1], pts[i], colour, all ? 3 : 2, cv::LINE_AA);
    for (const cv::Point& q : pts) cv::circle(img, q, 4, colour, cv::FILLED, cv::LINE_AA);
  }
  // the legend: a swatch and a name per line
  const int x0 = kLeft + kPlotW + kLegendGap;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int y = kTop + 20 + static_cast<int>(i) * 24;
    const bool all = i == names.size() - 1;
    const cv::Scalar& colour = kPalette[all ? kPaletteSize - 1 : i];
    cv::line(img, {x0, y - 5}, {x0 + 28, y - 5}, colour, all ? 3 : 2, cv::LINE_AA);
    put_text(img, names[i], {x0 + 36, y}, 0.0, 0.5);
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw InputError("noise_sweep.png: cannot be encoded");
  return std::string(png.begin(), png.end());
}

}  // namespace app
