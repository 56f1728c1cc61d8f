#include "perception/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace perception {
namespace {

void need(bool ok, const char* field, const char* expected) {
  if (!ok) throw std::invalid_argument(std::string("sensor: ") + field + ": expected " + expected);
}

// approximately standard normal from the pil stream (Irwin-Hall, as hand_draws.cpp): the
// per-frame values (exposure, white balance) stay on the episode's own generator
double gauss(pil::Rng& rng) {
  double s = -6.0;
  for (int i = 0; i < 12; ++i) s += rng.uniform();
  return s;
}

// the motion-blur kernel: a line of length `len` pixels along `dir`, normalised
cv::Mat line_kernel(const Eigen::Vector2d& dir, double len) {
  const int half = static_cast<int>(std::ceil(len / 2.0));
  const int size = 2 * half + 1;
  cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
  const Eigen::Vector2d d = dir.normalized() * (len / 2.0);
  // sampled densely along the segment, so that a short or slanted line keeps its weight
  const int steps = std::max(2, static_cast<int>(std::ceil(len * 4)));
  for (int i = 0; i <= steps; ++i) {
    const double t = -1.0 + 2.0 * i / steps;
    const double x = half + t * d.x(), y = half + t * d.y();
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto add = [&](int xx, int yy, double w) {
      if (xx >= 0 && yy >= 0 && xx < size && yy < size) k.at<float>(yy, xx) += static_cast<float>(w);
    };
    add(x0, y0, (1 - fx) * (1 - fy));
    add(x0 + 1, y0, fx * (1 - fy));
    add(x0, y0 + 1, (1 - fx) * fy);
    add(x0 + 1, y0 + 1, fx * fy);
  }
  k /= cv::sum(k)[0];
  return k;
}

}  // namespace

void check_sensor(const SensorSpec& s) {
  need(s.noise_scale >= 0 && s.noise_scale <= 10, "noise_scale", "a scale in [0, 10]");
  need(s.min_range_m >= 0 && s.min_range_m < s.max_range_m, "min_range_m",
       "a range in metres, >= 0 and below max_range_m");
  need(s.max_range_m > 0 && s.max_range_m <= 20, "max_range_m", "a range in (0, 20] metres");
  need(s.axial_a_mm >= 0 && s.axial_a_mm <= 100, "axial_a_mm", "millimetres in [0, 100]");
  need(s.axial_b_mm >= 0 && s.axial_b_mm <= 100, "axial_b_mm", "millimetres per m^2 in [0, 100]");
  need(s.axial_z0_m >= 0 && s.axial_z0_m <= 5, "axial_z0_m", "a depth in [0, 5] metres");
  need(s.edge_step_m > 0 && s.edge_step_m <= 1, "edge_step_m", "a depth step in (0, 1] metres");
  need(s.lateral_px >= 0 && s.lateral_px <= 10, "lateral_px", "pixels in [0, 10]");
  need(s.edge_dropout >= 0 && s.edge_dropout <= 1, "edge_dropout", "a share in [0, 1]");
  need(s.dropout >= 0 && s.dropout <= 1, "dropout", "a share in [0, 1]");
  need(s.quantization_mm >= 0 && s.quantization_mm <= 100, "quantization_mm",
       "millimetres in [0, 100] (0: none)");
  need(s.read_noise >= 0 && s.read_noise <= 50, "read_noise", "levels in [0, 50]");
  need(s.shot_noise >= 0 && s.shot_noise <= 5, "shot_noise", "a variance per level in [0, 5]");
  need(s.exposure_target > 0 && s.exposure_target <= 1, "exposure_target", "a share in (0, 1]");
  need(s.max_gain >= 1 && s.max_gain <= 64, "max_gain", "a gain in [1, 64]");
  need(s.exposure_sd >= 0 && s.exposure_sd <= 1, "exposure_sd", "a std dev in [0, 1]");
  need(s.white_balance_sd >= 0 && s.white_balance_sd <= 0.5, "white_balance_sd",
       "a std dev in [0, 0.5]");
  need(s.exposure_time_s >= 0 && s.exposure_time_s <= 0.2, "exposure_time_s",
       "seconds in [0, 0.2]");
}

double axial_sigma_m(const SensorSpec& s, double z) {
  const double dz = z - s.axial_z0_m;
  return s.noise_scale * 1e-3 * (s.axial_a_mm + s.axial_b_mm * dz * dz);
}

void apply_sensor(render::Frame& f, const SensorSpec& s, const SensorMotion& motion,
                  pil::Rng& rng) {
  const double k = s.noise_scale;
  if (k <= 0) return;
  if (f.rgb.type() != CV_8UC3 || f.depth.type() != CV_32FC1 || f.rgb.size() != f.depth.size())
    throw std::invalid_argument("sensor: expected a CV_8UC3 colour and a CV_32FC1 depth image");
  // the frame's draws: one seed for the per-pixel noise, then the per-frame values
  cv::RNG px(rng.next());
  const double exposure = std::exp(k * s.exposure_sd * gauss(rng));
  double gain[3];
  for (double& g : gain) g = exposure * std::max(0.2, 1.0 + k * s.white_balance_sd * gauss(rng));
  const int W = f.rgb.cols, H = f.rgb.rows;

  // motion blur: what moves is smeared along its motion, over what lies behind it
  const double len = k * motion.px.norm();
  cv::Mat blend;  // CV_32F, the moving share of each pixel (in the blurred box)
  cv::Rect box;
  if (len >= 0.5 && !motion.mask.empty() && cv::countNonZero(motion.mask) > 0) {
    const cv::Mat kernel = line_kernel(motion.px, len);
    const int pad = kernel.cols;
    box = cv::boundingRect(motion.mask);
    box = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
          cv::Rect(0, 0, W, H);
    cv::Mat m, rgb_f, blurred;
    motion.mask(box).convertTo(m, CV_32F, 1.0 / 255.0);
    cv::threshold(m, m, 0.0, 1.0, cv::THRESH_BINARY);
    f.rgb(box).convertTo(rgb_f, CV_32FC3);
    // the moving part premultiplied by its mask, smeared, then laid over the still part
    cv::Mat m3, moving;
    cv::merge(std::vector<cv::Mat>{m, m, m}, m3);
    cv::multiply(rgb_f, m3, moving);
    cv::filter2D(moving, blurred, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    cv::filter2D(m, blend, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    // the scene behind the moving part shows where it moved away: what is hidden there is
    // taken from the still pixels around (a mask-weighted box average)
    cv::Mat inv = cv::Scalar::all(1.0) - m, still, wsum, behind;
    cv::multiply(rgb_f, cv::Scalar::all(1.0) - m3, still);
    const cv::Size win(41, 41);
    cv::boxFilter(still, behind, -1, win);
    cv::boxFilter(inv, wsum, -1, win);
    cv::max(wsum, 1e-3, wsum);
    cv::Mat w3;
    cv::merge(std::vector<cv::Mat>{wsum, wsum, wsum}, w3);
    cv::divide(behind, w3, behind);
    cv::Mat background = still + behind.mul(m3);
    cv::Mat b3;
    cv::merge(std::vector<cv::Mat>{blend, blend, blend}, b3);
    cv::Mat out = blurred + background.mul(cv::Scalar::all(1.0) - b3);
    out.convertTo(f.rgb(box), CV_8UC3);
  }

  // colour: auto exposure (with its error) and white balance; the sensor's shot and read
  // noise are in the signal before the gain, so a dim frame brought up is noisier
  const cv::Scalar mean = cv::mean(f.rgb);
  const double level = std::max(1.0, (mean[0] + mean[1] + mean[2]) / 3.0);
  const double ae = std::clamp(255.0 * s.exposure_target / level, 1.0 / s.max_gain, s.max_gain);
  cv::Mat c;
  f.rgb.convertTo(c, CV_32FC3);
  cv::Mat n(H, W, CV_32FC3);
  px.fill(n, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
  const float read2 = static_cast<float>(s.read_noise * s.read_noise);
  const float shot = static_cast<float>(s.shot_noise);
  const float kf = static_cast<float>(k);
  const float g[3] = {static_cast<float>(ae * gain[0]), static_cast<float>(ae * gain[1]),
                      static_cast<float>(ae * gain[2])};
  // the signal at the sensor is the drawn level (the scene's light); the gain scales it and
  // its noise
  for (int v = 0; v < H; ++v) {
    float* cr = c.ptr<float>(v);
    const float* nr = n.ptr<float>(v);
    for (int i = 0; i < 3 * W; ++i) {
      const float I = std::max(cr[i], 0.0f);
      cr[i] = g[i % 3] * (I + kf * std::sqrt(read2 + shot * I) * nr[i]);
    }
  }
  c.convertTo(f.rgb, CV_8UC3);  // saturates

  // depth: edges (a step over 3x3 pixels), their lateral noise and missing pixels
  cv::Mat& z = f.depth;
  cv::Mat zmax, zmin, edge;
  cv::dilate(z, zmax, cv::Mat());
  cv::erode(z, zmin, cv::Mat());
  cv::compare(zmax - zmin, s.edge_step_m, edge, cv::CMP_GT);
  if (!blend.empty()) {
    // where the moving part is smeared over what is behind it, the depth is mixed: missing
    cv::Mat mixed;
    cv::inRange(blend, 0.15, 0.85, mixed);
    edge(box).setTo(255, mixed);
  }
  const cv::Mat src = z.clone();
  cv::Mat u(H, W, CV_32FC3);
  px.fill(u, cv::RNG::UNIFORM, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
  cv::Mat gz(H, W, CV_32FC1);
  px.fill(gz, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
  const double lat = k * s.lateral_px;
  const double p_edge = std::min(1.0, k * s.edge_dropout), p_any = std::min(1.0, k * s.dropout);
  const double q = s.quantization_mm * 1e-3;
  for (int v = 0; v < H; ++v) {
    float* zr = z.ptr<float>(v);
    const uchar* er = edge.ptr<uchar>(v);
    const float* ur = u.ptr<float>(v);
    const float* gr = gz.ptr<float>(v);
    for (int x = 0; x < W; ++x) {
      float d = zr[x];
      if (er[x]) {
        if (ur[3 * x] < p_edge) {
          zr[x] = 0.0f;
          continue;
        }
        // the depth of a neighbour: edges wander sideways (uniform over +-sqrt(3) sd)
        const int dx = static_cast<int>(std::lround(lat * (2.0 * ur[3 * x + 1] - 1.0) * 1.7));
        const int dy = static_cast<int>(std::lround(lat * (2.0 * ur[3 * x + 2] - 1.0) * 1.7));
        d = src.at<float>(std::clamp(v + dy, 0, H - 1), std::clamp(x + dx, 0, W - 1));
      }
      if (d <= 0.0f || ur[3 * x] > 1.0 - p_any) {
        zr[x] = 0.0f;
        continue;
      }
      double zz = d + axial_sigma_m(s, d) * gr[x];
      if (zz < s.min_range_m || zz > s.max_range_m) {
        zr[x] = 0.0f;
        continue;
      }
      if (q > 0) zz = std::round(zz / q) * q;
      zr[x] = static_cast<float>(zz);
    }
  }
}

}  // namespace perception
