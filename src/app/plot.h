// The drawing helpers that figure4.png, learning.png and figure4_bars.png share (figure.cpp):
// axes with a grid, ticks and labels, text, a palette and a legend, in OpenCV.
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "app/figure.h"

namespace app::plot {

inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
inline constexpr int kLeft = 95, kTop = 60, kPlotW = 470, kPlotH = 440, kGap = 115, kBottom = 100;
inline constexpr int kLegendGap = 30, kMargin = 20, kOffsetPx = 4, kCap = 4;
inline const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrid(228, 228, 228);
inline const cv::Scalar kFrame(120, 120, 120);

// a fixed palette (bgr) of well separated colours, tableau-like
inline const cv::Scalar kPalette[] = {
    {180, 119, 31}, {14, 127, 255},  {44, 160, 44},  {40, 39, 214},  {189, 103, 148},
    {75, 86, 140},  {194, 119, 227}, {34, 189, 188}, {207, 190, 23}, {0, 0, 0}};
inline constexpr int kPaletteSize = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));

// the plot area of one panel and the data ranges it maps
struct Axes {
  cv::Rect box;
  double x_lo = 0.0, x_hi = 1.0, y_hi = 1.0;
  cv::Point to_px(double x, double y, int dx) const {
    const double fx = (x - x_lo) / (x_hi - x_lo), fy = std::clamp(y / y_hi, 0.0, 1.0);
    return {box.x + cvRound(fx * box.width) + dx, box.y + box.height - cvRound(fy * box.height)};
  }
};

// a 1, 2 or 5 x 10^k step that splits span into about target parts
double nice_step(double span, int target);
// a tick label with as many decimals as the step needs
std::string format_tick(double v, double step);
// text whose baseline starts at org shifted by -align * its width; returns that width
int put_text(cv::Mat& img, const std::string& text, cv::Point org, double align, double scale,
             int thickness = 1);
// text rotated by 90 degrees counter-clockwise, centred on c
void put_vertical(cv::Mat& img, const std::string& text, cv::Point c, double scale);
// grid, frame, ticks, tick labels, axis labels and title of one panel
void draw_axes(cv::Mat& img, const Axes& ax, double x_step, double y_step, const std::string& title,
               const std::string& y_label, const std::string& x_label);
// the legend box: a swatch (line and marker) and the name of each method
void draw_legend(cv::Mat& img, cv::Point origin, int width,
                 const std::vector<std::string>& methods);
// figure 4's two panels: user gestures (left) and robot actions (right)
inline const char* const kPanelTitles[] = {"Hand gestures", "Robot actions"};
inline const char* const kPanelLabels[] = {"# hand gestures", "# robot actions"};
inline double SummaryRow::*const kPanelMeans[] = {&SummaryRow::gestures_mean,
                                                  &SummaryRow::actions_mean};
inline double SummaryRow::*const kPanelSds[] = {&SummaryRow::gestures_sd, &SummaryRow::actions_sd};

// 0 to a nice value a bit above top (1 when top is not positive), with its tick step
double nice_range(double top, double* step);
// the y range of a panel: nice_range of the largest mean + sd
double y_top(const std::vector<SummaryRow>& rows, double SummaryRow::*mean, double SummaryRow::*sd,
             double* step);

}  // namespace app::plot
