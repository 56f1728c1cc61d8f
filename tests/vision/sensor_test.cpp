// The head camera's sensor model (perception/sensor_model.h, issue 15): the ideal camera at
// noise scale 0, reproducible frames, the axial depth noise of Nguyen, Izadi and Lovell
// (2012), sigma_z = 1.2 mm + 1.9 mm (z - 0.4)^2, millimetre steps, the minimum range, missing
// pixels at depth edges, colour noise that grows with the scale, and motion blur.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "perception/sensor_model.h"

namespace {

using perception::SensorSpec;

render::Frame plane(double z, int w = 320, int h = 240, int grey = 128) {
  render::Frame f;
  f.rgb = cv::Mat(h, w, CV_8UC3, cv::Scalar::all(grey));
  f.depth = cv::Mat(h, w, CV_32FC1, cv::Scalar(static_cast<float>(z)));
  f.ids = cv::Mat(h, w, CV_32SC1, cv::Scalar(1));
  return f;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(Sensor, ScaleZeroIsTheIdealCameraAndDrawsNothing) {
  SensorSpec s;
  s.noise_scale = 0;
  render::Frame f = plane(1.0);
  const render::Frame ideal = plane(1.0);
  pil::Rng rng(7), untouched(7);
  perception::apply_sensor(f, s, {}, rng);
  EXPECT_TRUE(same(f.rgb, ideal.rgb));
  EXPECT_TRUE(same(f.depth, ideal.depth));
  EXPECT_EQ(rng.next(), untouched.next());
}

TEST(Sensor, TheSameStreamGivesTheSameFrame) {
  SensorSpec s;
  render::Frame a = plane(0.9), b = plane(0.9), c = plane(0.9);
  pil::Rng ra(11), rb(11), rc(12);
  perception::apply_sensor(a, s, {}, ra);
  perception::apply_sensor(b, s, {}, rb);
  perception::apply_sensor(c, s, {}, rc);
  EXPECT_TRUE(same(a.rgb, b.rgb));
  EXPECT_TRUE(same(a.depth, b.depth));
  EXPECT_FALSE(same(a.depth, c.depth));
  EXPECT_FALSE(same(a.rgb, c.rgb));
}

// the spread of the depth error over a plane, the missing pixels left out
double depth_sd(const render::Frame& f, double z, int* missing) {
  double s = 0, s2 = 0;
  int n = 0;
  *missing = 0;
  for (int v = 0; v < f.depth.rows; ++v)
    for (int u = 0; u < f.depth.cols; ++u) {
      const float d = f.depth.at<float>(v, u);
      if (d == 0.0f) {
        ++*missing;
        continue;
      }
      s += d - z;
      s2 += (d - z) * (d - z);
      ++n;
    }
  return std::sqrt(s2 / n - (s / n) * (s / n));
}

TEST(Sensor, AxialNoiseGrowsWithTheSquareOfTheDistanceInMillimetreSteps) {
  SensorSpec s;
  s.dropout = 0;
  for (const double z : {0.5, 1.0, 1.6, 2.4}) {
    render::Frame f = plane(z);
    pil::Rng rng(3);
    perception::apply_sensor(f, s, {}, rng);
    int missing = 0;
    const double sd = depth_sd(f, z, &missing);
    const double sigma = 1e-3 * (1.2 + 1.9 * (z - 0.4) * (z - 0.4));
    EXPECT_NEAR(perception::axial_sigma_m(s, z), sigma, 1e-12);
    // the quantization (1 mm) adds 1/12 mm^2 of variance
    EXPECT_NEAR(sd, std::sqrt(sigma * sigma + 1e-6 / 12), 0.08 * sigma) << "z = " << z;
    EXPECT_EQ(missing, 0);
    for (int u = 0; u < 50; ++u) {
      const double mm = f.depth.at<float>(100, u) * 1000.0;
      EXPECT_NEAR(mm, std::round(mm), 2e-3) << "not whole millimetres at z = " << z;
    }
  }
  // twice the scale, twice the spread
  s.quantization_mm = 0;
  s.noise_scale = 2;
  render::Frame f = plane(1.5);
  pil::Rng rng(3);
  perception::apply_sensor(f, s, {}, rng);
  int missing = 0;
  EXPECT_NEAR(depth_sd(f, 1.5, &missing), 2 * 1e-3 * (1.2 + 1.9 * 1.1 * 1.1), 2e-4);
}

TEST(Sensor, NothingNearerThanTheMinimumRange) {
  SensorSpec s;
  render::Frame f = plane(0.25);
  pil::Rng rng(1);
  perception::apply_sensor(f, s, {}, rng);
  EXPECT_EQ(cv::countNonZero(f.depth), 0);
}

TEST(Sensor, DepthEdgesLosePixelsAndWanderTheRestDoesNot) {
  SensorSpec s;
  // a near box (0.8 m) in front of a far wall (2 m): its outline is a depth edge
  render::Frame f = plane(2.0);
  const cv::Rect box(100, 60, 120, 120);
  f.depth(box).setTo(0.8f);
  render::Frame ideal;
  ideal.depth = f.depth.clone();
  pil::Rng rng(5);
  perception::apply_sensor(f, s, {}, rng);
  cv::Mat zmax, zmin, edge;
  cv::dilate(ideal.depth, zmax, cv::Mat());
  cv::erode(ideal.depth, zmin, cv::Mat());
  cv::compare(zmax - zmin, 0.03, edge, cv::CMP_GT);
  int edge_n = 0, edge_missing = 0, edge_moved = 0, other_n = 0, other_missing = 0;
  for (int v = 0; v < f.depth.rows; ++v)
    for (int u = 0; u < f.depth.cols; ++u) {
      const float d = f.depth.at<float>(v, u), d0 = ideal.depth.at<float>(v, u);
      if (edge.at<uchar>(v, u)) {
        ++edge_n;
        if (d == 0.0f) ++edge_missing;
        else if (std::abs(d - d0) > 0.5) ++edge_moved;  // took the other side's depth
      } else {
        ++other_n;
        if (d == 0.0f) ++other_missing;
      }
    }
  EXPECT_NEAR(static_cast<double>(edge_missing) / edge_n, s.edge_dropout, 0.06);
  EXPECT_GT(edge_moved, edge_n / 10);  // lateral noise: an edge pixel shows its neighbour
  EXPECT_NEAR(static_cast<double>(other_missing) / other_n, s.dropout, 0.0015);
}

double colour_sd(const render::Frame& f) {
  cv::Scalar mean, sd;
  cv::Mat grey;
  cv::meanStdDev(f.rgb, mean, sd);
  return (sd[0] + sd[1] + sd[2]) / 3;
}

TEST(Sensor, ColourNoiseExposureAndWhiteBalanceGrowWithTheScale) {
  SensorSpec s;
  double prev = 0;
  for (const double k : {0.5, 1.0, 2.0, 3.0}) {
    s.noise_scale = k;
    render::Frame f = plane(1.0, 320, 240, 100);
    pil::Rng rng(9);
    perception::apply_sensor(f, s, {}, rng);
    const double sd = colour_sd(f);
    EXPECT_GT(sd, prev) << "scale " << k;
    prev = sd;
  }
  // at scale 1 the noise of a mid grey is the read and shot noise times the gain
  s.noise_scale = 1;
  s.exposure_sd = 0;
  s.white_balance_sd = 0;
  render::Frame f = plane(1.0, 320, 240, 107);  // 107 = 0.42 * 255: auto exposure's gain 1
  pil::Rng rng(4);
  perception::apply_sensor(f, s, {}, rng);
  EXPECT_NEAR(colour_sd(f), std::sqrt(4.0 + 0.05 * 107), 0.3);
  // the exposure and white balance vary between frames: the mean colour differs
  s.exposure_sd = 0.12;
  s.white_balance_sd = 0.04;
  cv::Scalar m[2];
  for (int i = 0; i < 2; ++i) {
    render::Frame g = plane(1.0, 320, 240, 107);
    pil::Rng r(100 + i);
    perception::apply_sensor(g, s, {}, r);
    m[i] = cv::mean(g.rgb);
  }
  EXPECT_GT(std::abs(m[0][0] - m[1][0]) + std::abs(m[0][1] - m[1][1]) + std::abs(m[0][2] - m[1][2]),
            3.0);
}

TEST(Sensor, AutoExposureBringsADimFrameUpWithItsNoise) {
  SensorSpec s;
  s.exposure_sd = 0;
  s.white_balance_sd = 0;
  render::Frame dim = plane(1.0, 320, 240, 30), mid = plane(1.0, 320, 240, 107);
  pil::Rng a(2), b(2);
  perception::apply_sensor(dim, s, {}, a);
  perception::apply_sensor(mid, s, {}, b);
  EXPECT_NEAR(cv::mean(dim.rgb)[1], 107, 4);  // gain 3.6
  EXPECT_GT(colour_sd(dim), 1.5 * colour_sd(mid));
}

TEST(Sensor, WhatMovesIsSmearedAlongItsMotion) {
  SensorSpec s;
  s.read_noise = 0;
  s.shot_noise = 0;
  s.exposure_sd = 0;
  s.white_balance_sd = 0;
  s.exposure_target = 0.1;
  s.max_gain = 1;
  auto frame = [] {
    render::Frame f = plane(1.0, 200, 100, 0);
    f.rgb(cv::Rect(80, 30, 40, 40)).setTo(cv::Scalar::all(200));
    return f;
  };
  perception::SensorMotion m;
  m.mask = cv::Mat::zeros(100, 200, CV_8UC1);
  m.mask(cv::Rect(80, 30, 40, 40)).setTo(255);
  m.px = Eigen::Vector2d(12, 0);  // 12 px across, none down
  render::Frame still = frame(), moving = frame();
  pil::Rng a(1), b(1);
  perception::apply_sensor(still, s, {}, a);
  perception::apply_sensor(moving, s, m, b);
  // along the row: a sharp step when still, a ramp about 12 px wide when moving
  auto ramp = [](const render::Frame& f) {
    int n = 0;
    for (int u = 60; u < 140; ++u) {
      const int g = f.rgb.at<cv::Vec3b>(50, u)[1];
      if (g > 20 && g < 180) ++n;
    }
    return n;
  };
  EXPECT_LE(ramp(still), 0);
  EXPECT_GE(ramp(moving), 16);  // both sides of the square, about 8 to 10 px each
  // not down the column
  EXPECT_EQ(moving.rgb.at<cv::Vec3b>(25, 100)[1], 0);
  // the mixed pixels at the smeared outline have no depth
  EXPECT_EQ(moving.depth.at<float>(50, 78), 0.0f);
}

TEST(Sensor, FieldsOutOfRangeAreNamed) {
  SensorSpec s;
  s.edge_dropout = 1.5;
  try {
    perception::check_sensor(s);
    FAIL() << "accepted edge_dropout 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("edge_dropout"), std::string::npos) << e.what();
  }
}

}  // namespace
