#include "app/charts.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <opencv2/imgcodecs.hpp>

#include "app/plot.h"
#include "app/sweep.h"

namespace app {
namespace {
using namespace plot;

std::vector<std::string> methods_of(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& m : names)
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

int legend_width(const std::vector<std::string>& methods) {
  int w = 0;
  for (const auto& m : methods) {
    int base = 0;
    w = std::max(w, cv::getTextSize(m, kFont, 0.55, 1, &base).width);
  }
  return std::max(w + 80, 120);
}

}  // namespace

bool write_learning_png(const std::string& path, const std::vector<MeanLeg>& curves) {
  if (curves.empty()) return false;
  try {
    std::vector<std::string> names;
    std::vector<std::pair<double, double>> rates;  // the conditions: (rate, noise scale)
    int legs = 1;
    double top = 0.0;
    for (const auto& c : curves) {
      names.push_back(c.method);
      if (std::find(rates.begin(), rates.end(), std::pair{c.detection_rate, c.noise_scale}) ==
          rates.end())
        rates.emplace_back(c.detection_rate, c.noise_scale);
      legs = std::max(legs, c.leg);
      if (std::isfinite(c.gestures)) top = std::max(top, c.gestures);
    }
    std::sort(rates.begin(), rates.end());
    const auto methods = methods_of(names);
    double y_step = 1.0;
    const double y_hi = nice_range(top, &y_step);
    const double x_step = legs <= 12 ? 1.0 : nice_step(legs, 8);

    const int n = static_cast<int>(rates.size());
    const int legend_w = legend_width(methods);
    const int legend_x = kLeft + n * kPlotW + (n - 1) * kGap + kLegendGap;
    const int legend_h = 48 + 28 * static_cast<int>(methods.size());
    const int height = std::max(kTop + kPlotH + kBottom, kTop + legend_h + kMargin);
    cv::Mat img(height, legend_x + legend_w + kMargin, CV_8UC3, kWhite);
    for (int p = 0; p < n; ++p) {
      Axes ax;
      ax.box = cv::Rect(kLeft + p * (kPlotW + kGap), kTop, kPlotW, kPlotH);
      ax.x_lo = 0.5;
      ax.x_hi = legs + 0.5;
      ax.y_hi = y_hi;
      const std::string title =
          "Gestures per leg, " + condition_label(rates[p].first, rates[p].second);
      draw_axes(img, ax, x_step, y_step, title, "# hand gestures (mean)",
                "leg (order of delivery)");
      for (size_t m = 0; m < methods.size(); ++m) {
        const cv::Scalar& colour = kPalette[m % kPaletteSize];
        std::vector<cv::Point> pts;
        for (const auto& c : curves)
          if (c.method == methods[m] && std::pair{c.detection_rate, c.noise_scale} == rates[p] &&
              std::isfinite(c.gestures))
            pts.push_back(ax.to_px(c.leg, c.gestures, 0));
        for (size_t i = 1; i < pts.size(); ++i)
          cv::line(img, pts[i - 1], pts[i], colour, 2, cv::LINE_AA);
        for (const auto& q : pts) {
          cv::circle(img, q, 4, colour, cv::FILLED, cv::LINE_AA);
          cv::circle(img, q, 4, kWhite, 1, cv::LINE_AA);
        }
      }
    }
    draw_legend(img, {legend_x, kTop}, legend_w, methods);
    return write_png_as(img, path);
  } catch (const std::exception&) {
    return false;
  }
}

bool write_figure4_bars(const std::string& path, const std::vector<SummaryRow>& rows) {
  if (rows.empty()) return false;
  try {
    const int n = static_cast<int>(rows.size());
    int label_w = 0;
    for (const auto& r : rows) {
      int base = 0;
      label_w = std::max(label_w, cv::getTextSize(r.method, kFont, 0.45, 1, &base).width);
    }
    const int slot = std::max(40, label_w + 12);
    const int plot_w = std::max(kPlotW, slot * n);
    cv::Mat img(kTop + kPlotH + kBottom, kLeft + 2 * plot_w + kGap + kMargin, CV_8UC3, kWhite);
    for (int p = 0; p < 2; ++p) {
      Axes ax;
      ax.box = cv::Rect(kLeft + p * (plot_w + kGap), kTop, plot_w, kPlotH);
      ax.x_lo = 1.0;  // bar i spans [1 + i, 2 + i]: no multiple of the x step falls inside
      ax.x_hi = n + 1.0;
      double y_step = 1.0;
      ax.y_hi = y_top(rows, kPanelMeans[p], kPanelSds[p], &y_step);
      const std::string title =
          std::string(kPanelTitles[p]) + ", " +
          condition_label(rows.front().detection_rate, rows.front().noise_scale);
      draw_axes(img, ax, 10.0 * (n + 1), y_step, title, kPanelLabels[p], "");
      const int bottom = ax.box.y + ax.box.height;
      for (int i = 0; i < n; ++i) {
        const SummaryRow& r = rows[i];
        const cv::Scalar& colour = kPalette[i % kPaletteSize];
        const double mean = std::isfinite(r.*kPanelMeans[p]) ? r.*kPanelMeans[p] : 0.0;
        const double sd = std::isfinite(r.*kPanelSds[p]) ? std::abs(r.*kPanelSds[p]) : 0.0;
        const cv::Point top_left = ax.to_px(1 + i + 0.18, mean, 0);
        const cv::Point bottom_right = ax.to_px(1 + i + 0.82, 0.0, 0);
        cv::rectangle(img, cv::Rect(top_left, bottom_right), colour, cv::FILLED, cv::LINE_AA);
        const cv::Point lo = ax.to_px(1 + i + 0.5, mean - sd, 0),
                        hi = ax.to_px(1 + i + 0.5, mean + sd, 0);
        cv::line(img, lo, hi, kBlack, 1, cv::LINE_AA);
        cv::line(img, {lo.x - kCap, lo.y}, {lo.x + kCap, lo.y}, kBlack, 1, cv::LINE_AA);
        cv::line(img, {hi.x - kCap, hi.y}, {hi.x + kCap, hi.y}, kBlack, 1, cv::LINE_AA);
        put_text(img, r.method, {ax.to_px(1 + i + 0.5, 0.0, 0).x, bottom + 22}, 0.5, 0.45);
      }
    }
    return write_png_as(img, path);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace app
