#include "app/figure.h"

#include "app/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace app {
namespace plot {

// a 1, 2 or 5 x 10^k step that splits span into about target parts
double nice_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double f = norm < 1.5 ? 1.0 : norm < 3.5 ? 2.0 : norm < 7.5 ? 5.0 : 10.0;
  return f * mag;
}

// a tick label with as many decimals as the step needs
std::string format_tick(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// text whose baseline starts at org shifted by -align * its width (0 left, 0.5 centre, 1 right);
// returns that width
int put_text(cv::Mat& img, const std::string& text, cv::Point org, double align, double scale,
             int thickness) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, kFont, scale, thickness, &base);
  const cv::Point p(org.x - cvRound(align * sz.width), org.y);
  cv::putText(img, text, p, kFont, scale, kBlack, thickness, cv::LINE_AA);
  return sz.width;
}

// text rotated by 90 degrees counter-clockwise, centred on c
void put_vertical(cv::Mat& img, const std::string& text, cv::Point c, double scale) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::Mat tmp(sz.height + base + 4, sz.width + 4, CV_8UC3, kWhite);
  cv::putText(tmp, text, {2, sz.height + 2}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::rotate(tmp, tmp, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect want(c.x - tmp.cols / 2, c.y - tmp.rows / 2, tmp.cols, tmp.rows);
  const cv::Rect r = want & cv::Rect(0, 0, img.cols, img.rows);
  if (r.area() <= 0) return;
  tmp(cv::Rect(r.x - want.x, r.y - want.y, r.width, r.height)).copyTo(img(r));
}

// grid, frame, ticks, tick labels, axis labels and title of one panel
void draw_axes(cv::Mat& img, const Axes& ax, double x_step, double y_step, const std::string& title,
               const std::string& y_label, const std::string& x_label) {
  const cv::Rect& b = ax.box;
  const int bottom = b.y + b.height;
  // horizontal grid lines and y ticks
  int label_w = 0;
  for (int k = 0; k * y_step <= ax.y_hi * (1.0 + 1e-9); ++k) {
    const int y = ax.to_px(ax.x_lo, k * y_step, 0).y;
    if (k > 0 && y > b.y) cv::line(img, {b.x + 1, y}, {b.x + b.width - 1, y}, kGrid, 1);
    cv::line(img, {b.x - 5, y}, {b.x, y}, kBlack, 1, cv::LINE_AA);
    label_w = std::max(label_w,
                       put_text(img, format_tick(k * y_step, y_step), {b.x - 9, y + 5}, 1.0, 0.5));
  }
  // vertical grid lines and x ticks
  for (double k = std::ceil(ax.x_lo / x_step - 1e-9); k * x_step <= ax.x_hi + 1e-9; k += 1.0) {
    const double v = k * x_step;
    const int x = ax.to_px(v, 0.0, 0).x;
    if (x > b.x && x < b.x + b.width) cv::line(img, {x, b.y + 1}, {x, bottom - 1}, kGrid, 1);
    cv::line(img, {x, bottom}, {x, bottom + 5}, kBlack, 1, cv::LINE_AA);
    put_text(img, format_tick(v, x_step), {x, bottom + 22}, 0.5, 0.5);
  }
  // frame, axis labels and title
  cv::rectangle(img, b, kFrame, 1, cv::LINE_AA);
  cv::line(img, {b.x, b.y}, {b.x, bottom}, kBlack, 1, cv::LINE_AA);
  cv::line(img, {b.x, bottom}, {b.x + b.width, bottom}, kBlack, 1, cv::LINE_AA);
  put_text(img, x_label, {b.x + b.width / 2, bottom + 55}, 0.5, 0.65);
  put_vertical(img, y_label, {b.x - label_w - 30, b.y + b.height / 2}, 0.65);
  put_text(img, title, {b.x + b.width / 2, b.y - 20}, 0.5, 0.75, 2);
}

// the legend box: a swatch (line and marker) and the name of each method
void draw_legend(cv::Mat& img, cv::Point origin, int width,
                 const std::vector<std::string>& methods) {
  constexpr int kRow = 28, kPad = 12, kSwatch = 34;
  const int height = 2 * kPad + 24 + kRow * static_cast<int>(methods.size());
  cv::rectangle(img, {origin.x, origin.y, width, height}, kFrame, 1, cv::LINE_AA);
  put_text(img, "method", {origin.x + kPad, origin.y + kPad + 14}, 0.0, 0.6, 2);
  for (size_t m = 0; m < methods.size(); ++m) {
    const cv::Scalar& colour = kPalette[m % kPaletteSize];
    const int y = origin.y + kPad + 24 + kRow * static_cast<int>(m) + kRow / 2;
    const int x = origin.x + kPad;
    cv::line(img, {x, y}, {x + kSwatch, y}, colour, 2, cv::LINE_AA);
    cv::circle(img, {x + kSwatch / 2, y}, 5, colour, cv::FILLED, cv::LINE_AA);
    put_text(img, methods[m], {x + kSwatch + 10, y + 5}, 0.0, 0.55);
  }
}

double nice_range(double top, double* step) {
  if (!(top > 0.0) || !std::isfinite(top)) top = 1.0;
  *step = nice_step(top * 1.05, 6);
  return std::ceil(top * 1.05 / *step) * *step;
}

double y_top(const std::vector<SummaryRow>& rows, double SummaryRow::*mean, double SummaryRow::*sd,
             double* step) {
  double top = 0.0;
  for (const auto& r : rows) {
    const double s = std::isfinite(r.*sd) ? std::abs(r.*sd) : 0.0;
    if (std::isfinite(r.*mean)) top = std::max(top, r.*mean + s);
  }
  return nice_range(top, step);
}

}  // namespace plot

namespace {
using namespace plot;

// one line per method with circle markers at the means and +-1 sd error bars
void draw_series(cv::Mat& img, const Axes& ax, const std::vector<std::string>& methods,
                 const std::vector<SummaryRow>& rows, double SummaryRow::*mean,
                 double SummaryRow::*sd) {
  const int n = static_cast<int>(methods.size());
  for (int m = 0; m < n; ++m) {
    const cv::Scalar& colour = kPalette[m % kPaletteSize];
    const int dx = cvRound((m - (n - 1) / 2.0) * kOffsetPx);
    // this method's finite rows, by detection rate
    std::vector<SummaryRow> own;
    for (const auto& r : rows)
      if (r.method == methods[m] && std::isfinite(r.detection_rate) && std::isfinite(r.*mean))
        own.push_back(r);
    std::stable_sort(own.begin(), own.end(), [](const SummaryRow& a, const SummaryRow& b) {
      return a.detection_rate < b.detection_rate;
    });
    // the connecting line
    for (size_t i = 1; i < own.size(); ++i)
      cv::line(img, ax.to_px(own[i - 1].detection_rate, own[i - 1].*mean, dx),
               ax.to_px(own[i].detection_rate, own[i].*mean, dx), colour, 2, cv::LINE_AA);
    // error bars with caps, then the markers on top
    for (const auto& r : own) {
      const double s = std::isfinite(r.*sd) ? std::abs(r.*sd) : 0.0;
      const cv::Point lo = ax.to_px(r.detection_rate, r.*mean - s, dx);
      const cv::Point hi = ax.to_px(r.detection_rate, r.*mean + s, dx);
      cv::line(img, lo, hi, colour, 1, cv::LINE_AA);
      cv::line(img, {lo.x - kCap, lo.y}, {lo.x + kCap, lo.y}, colour, 1, cv::LINE_AA);
      cv::line(img, {hi.x - kCap, hi.y}, {hi.x + kCap, hi.y}, colour, 1, cv::LINE_AA);
    }
    for (const auto& r : own) {
      const cv::Point p = ax.to_px(r.detection_rate, r.*mean, dx);
      cv::circle(img, p, 5, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(img, p, 5, kWhite, 1, cv::LINE_AA);
    }
  }
}

}  // namespace

bool write_png_as(const cv::Mat& image, const std::string& path) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) return false;
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  return static_cast<bool>(out);
}

bool write_figure4(const std::string& path, const std::vector<SummaryRow>& rows,
                   const std::string& x_label) {
  if (rows.empty()) return false;
  try {
    // methods in order of first appearance, and the detection-rate range
    std::vector<std::string> methods;
    double d_lo = INFINITY, d_hi = -INFINITY;
    for (const auto& r : rows) {
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
        methods.push_back(r.method);
      if (std::isfinite(r.detection_rate)) {
        d_lo = std::min(d_lo, r.detection_rate);
        d_hi = std::max(d_hi, r.detection_rate);
      }
    }
    if (d_lo > d_hi) d_lo = d_hi = 0.0;
    const double pad = d_hi > d_lo ? 0.1 * (d_hi - d_lo) : 0.1;
    const double x_lo = d_lo - pad, x_hi = d_hi + pad;
    const double x_step = nice_step(x_hi - x_lo, 5);

    // image size with a legend column sized to the longest method name
    int legend_w = 0;
    for (const auto& m : methods) {
      int base = 0;
      legend_w = std::max(legend_w, cv::getTextSize(m, kFont, 0.55, 1, &base).width);
    }
    legend_w = std::max(legend_w + 80, 120);
    const int legend_x = kLeft + 2 * kPlotW + kGap + kLegendGap;
    const int legend_h = 48 + 28 * static_cast<int>(methods.size());
    const int height = std::max(kTop + kPlotH + kBottom, kTop + legend_h + kMargin);
    cv::Mat img(height, legend_x + legend_w + kMargin, CV_8UC3, kWhite);

    // the two panels
    for (int p = 0; p < 2; ++p) {
      Axes ax;
      ax.box = cv::Rect(kLeft + p * (kPlotW + kGap), kTop, kPlotW, kPlotH);
      ax.x_lo = x_lo;
      ax.x_hi = x_hi;
      double y_step = 1.0;
      ax.y_hi = y_top(rows, kPanelMeans[p], kPanelSds[p], &y_step);
      draw_axes(img, ax, x_step, y_step, kPanelTitles[p], kPanelLabels[p], x_label);
      draw_series(img, ax, methods, rows, kPanelMeans[p], kPanelSds[p]);
    }
    draw_legend(img, {legend_x, kTop}, legend_w, methods);

    return write_png_as(img, path);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace app
