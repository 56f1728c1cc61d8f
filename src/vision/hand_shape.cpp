// The hand's shape (docs/vision.md, "The detector", steps 3 and 4): the wrist cut that keeps
// the hand of a blob the forearm is joined to, and the feature vector the classifier reads.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "vision/detector_model.h"

namespace vision::detail {

using Eigen::Vector3d;

namespace {
// a hand is at most this long; a longer blob has the forearm in it (a skin-like sleeve)
constexpr double kMaxHandExtent = 0.24;
constexpr double kKeepHand = 0.21;
// The forearm in what the wrist cut keeps (kKeepHand from the hand's end): a band of one
// width (a sleeve, a bare arm) from the cut towards the hand, which ends at the wrist, where
// the palm or the fist is wider or narrower. The width of each kSlice of the points' distance
// from the hand's end (from_end) is their spread across the axis `a` and the line of sight
// (the 10th to the 90th percentile; c: the points' centroid); the arm's is that of the
// kArmSlices slices at the cut.
// Walking from the cut towards the hand, the band ends before the first two slices in a row
// whose width differs from the arm's by more than kBandTolerance of it (at least 8 mm). The
// hand is then kept to there, but never less than kLeastHandLength; kKeepHand where the cut
// end is not a band of a forearm's width (kArmWidth) at least kArmSlices + 1 long.
constexpr double kSlice = 0.01;
constexpr int kArmSlices = 4;
constexpr double kBandTolerance = 0.15;
constexpr double kLeastHandLength = 0.09;
constexpr double kWiderHand = 1.4;
constexpr double kArmWidth[2] = {0.018, 0.09};

constexpr int kMaxSlices = static_cast<int>(kMaxHandExtent / kSlice) + 1;
template <typename FromEnd>
double forearm_band_end(const std::vector<Vector3d>& pts, const Vector3d& c, FromEnd from_end,
                        double len, const Vector3d& a, const PinholeCamera& cam) {
  const int n = std::min(kMaxSlices, static_cast<int>(len / kSlice));
  if (n < kArmSlices + 1) return len;
  std::array<std::vector<double>, kMaxSlices> across;
  const Vector3d b = a.cross(c - cam.X_WC.translation()).normalized();
  for (const Vector3d& p : pts) {
    const int k = static_cast<int>(from_end(p) / kSlice);
    if (k >= 0 && k < n) across[static_cast<std::size_t>(k)].push_back((p - c).dot(b));
  }
  std::array<double, kMaxSlices> width{};
  for (int k = 0; k < n; ++k) {
    std::vector<double>& v = across[static_cast<std::size_t>(k)];
    if (v.size() < 5) {
      width[static_cast<std::size_t>(k)] = -1;
      continue;
    }
    const auto at = [&](double q) {
      auto it = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
      std::nth_element(v.begin(), it, v.end());
      return *it;
    };
    width[static_cast<std::size_t>(k)] = at(0.9) - at(0.1);
  }
  std::array<double, kArmSlices> arm{};
  for (int i = 0; i < kArmSlices; ++i) {
    arm[static_cast<std::size_t>(i)] = width[static_cast<std::size_t>(n - 1 - i)];
    if (arm[static_cast<std::size_t>(i)] < 0) return len;
  }
  std::sort(arm.begin(), arm.end());
  const double w0 = 0.5 * (arm[kArmSlices / 2 - 1] + arm[kArmSlices / 2]);
  if (w0 < kArmWidth[0] || w0 > kArmWidth[1]) return len;
  const double tol = std::max(0.008, kBandTolerance * w0);
  auto off = [&](int k) {
    const double w = width[static_cast<std::size_t>(k)];
    return w < 0 || std::abs(w - w0) > tol;
  };
  const int least = static_cast<int>(kLeastHandLength / kSlice + 0.5);
  int k = n - 1;
  while (k - 1 >= least && !(off(k - 1) && (k - 2 < 0 || off(k - 2)))) --k;
  // slices k .. n-1 are the band
  if (n - k < kArmSlices + 1) return len;
  // the hand beyond the band is wider than the band somewhere (the palm, the fist): a band as
  // wide as the widest of the hand is the palm itself (a pointing hand's, beyond its finger)
  double widest = 0;
  for (int i = 0; i < k; ++i) widest = std::max(widest, width[static_cast<std::size_t>(i)]);
  if (widest < kWiderHand * w0) return len;
  return k * kSlice;
}

}  // namespace

Frame3 view_frame(const Vector3d& c, const PinholeCamera& cam) {
  Frame3 f;
  f.c = c;
  f.v = (c - cam.X_WC.translation()).normalized();
  Vector3d up = Vector3d::UnitZ() - Vector3d::UnitZ().dot(f.v) * f.v;
  if (up.norm() < 1e-6) up = cam.X_WC.linear() * Vector3d(0, -1, 0);
  f.up = up.normalized();
  f.right = f.v.cross(f.up);
  return f;
}

// principal axes of points (columns by decreasing variance) and their standard deviations
void pca(const std::vector<Vector3d>& pts, const Vector3d& mean, Eigen::Matrix3d& axes,
         Vector3d& sd) {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : pts) C += (p - mean) * (p - mean).transpose();
  C /= std::max<double>(1.0, static_cast<double>(pts.size()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  for (int i = 0; i < 3; ++i) {
    axes.col(i) = es.eigenvectors().col(2 - i);
    sd[i] = std::sqrt(std::max(0.0, es.eigenvalues()[2 - i]));
  }
}

// A hand longer than kMaxHandExtent along its main axis has the forearm in it (a sleeve of
// the skin's colour, or a bare arm): the end farther from the camera is the arm's, and only
// the kKeepHand nearest the other end is kept, in the points and in the mask. Of a shorter
// one, the end nearer the user's body (face_W; none known: nothing is cut) is the arm's, if
// the forearm is in it. Either way a forearm band at the arm's end (forearm_band_end) is then
// cut off at the wrist.
void cut_at_wrist(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam,
                  const std::optional<Vector3d>& face_W) {
  Eigen::Matrix3d axes;
  Vector3d sd;
  pca(obs.points_W, obs.centroid_W, axes, sd);
  const Vector3d a = axes.col(0);
  double lo = 1e9, hi = -1e9;
  for (const Vector3d& p : obs.points_W) {
    const double t = (p - obs.centroid_W).dot(a);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  bool hand_at_lo;
  double len = hi - lo;
  if (hi - lo > kMaxHandExtent) {
    // the hand is the end nearer the camera: the end nearer (along the axis) to the blob's
    // nearest point (the robust nearest: the mean of its nearest 2 %)
    const Vector3d eye = cam.X_WC.translation();
    std::vector<std::pair<double, double>> by_range;  // (distance from the camera, t)
    by_range.reserve(obs.points_W.size());
    for (const Vector3d& p : obs.points_W)
      by_range.emplace_back((p - eye).norm(), (p - obs.centroid_W).dot(a));
    const std::size_t n_near = std::max<std::size_t>(1, by_range.size() / 50);
    std::partial_sort(by_range.begin(), by_range.begin() + n_near, by_range.end());
    double t_near = 0;
    for (std::size_t i = 0; i < n_near; ++i) t_near += by_range[i].second;
    t_near /= static_cast<double>(n_near);
    hand_at_lo = t_near - lo < hi - t_near;
    len = kKeepHand;
  } else {
    // no longer than a hand, but the forearm may still be in it: the end nearer the user's
    // body (the vertical line through their face, along the floor) is the arm's, if any
    if (!face_W) return;
    auto off_body = [&](double t) {
      const Vector3d p = obs.centroid_W + t * a - *face_W;
      return std::hypot(p.x(), p.y());
    };
    hand_at_lo = off_body(lo) > off_body(hi);
  }
  // how far a point lies from the hand's end, along the axis
  auto from_end = [&](const Vector3d& p) {
    const double t = (p - obs.centroid_W).dot(a);
    return hand_at_lo ? t - lo : hi - t;
  };
  const double keep_to = forearm_band_end(obs.points_W, obs.centroid_W, from_end, len, a, cam);
  if (keep_to >= hi - lo) return;
  auto keep = [&](const Vector3d& p) { return from_end(p) <= keep_to; };
  std::vector<Vector3d> kept;
  Vector3d sum = Vector3d::Zero();
  for (const Vector3d& p : obs.points_W)
    if (keep(p)) kept.push_back(p), sum += p;
  int x0 = obs.mask.cols, y0 = obs.mask.rows, x1 = -1, y1 = -1, pixels = 0;
  for (int r = obs.box.y; r < obs.box.y + obs.box.height; ++r) {
    uchar* m = obs.mask.ptr<uchar>(r);
    for (int c = obs.box.x; c < obs.box.x + obs.box.width; ++c) {
      if (!m[c]) continue;
      if (!keep(cam.unproject(c, r, z.at<float>(r, c)))) {
        m[c] = 0;
        continue;
      }
      ++pixels;
      x0 = std::min(x0, c), y0 = std::min(y0, r), x1 = std::max(x1, c), y1 = std::max(y1, r);
    }
  }
  if (kept.size() < 8 || pixels == 0) return;
  obs.points_W = std::move(kept);
  obs.centroid_W = sum / static_cast<double>(obs.points_W.size());
  obs.box = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  obs.pixels = pixels;
}


void hand_features(HandObservation& obs, const cv::Mat& z, const PinholeCamera& cam,
                   double z_ref, const DetectorOptions& opt,
                   std::vector<std::vector<cv::Point>>& contours, std::vector<cv::Point>& hull,
                   cv::Mat& outline, cv::Mat& dt, const cv::Mat& occluders) {
  // features: occupancy and relative depth on a metric grid across the line of sight, world
  // up at the top; then global shape values
  const Frame3 f = view_frame(obs.centroid_W, cam);
  obs.features.assign(kFeatures, 0.0f);
  std::vector<double> occ(kGrid * kGrid, 0.0), dep(kGrid * kGrid, 0.0);
  double m3 = 0, m2u = 0, m3r = 0, m2r = 0;
  for (const Vector3d& p : obs.points_W) {
    const Vector3d d = p - f.c;
    const double a = d.dot(f.right), b = d.dot(f.up), w = d.dot(f.v);
    m2u += b * b;
    m3 += b * b * b;
    m2r += a * a;
    m3r += a * a * a;
    const int gx = static_cast<int>(std::floor((a / kWindow + 0.5) * kGrid));
    const int gy = static_cast<int>(std::floor((0.5 - b / kWindow) * kGrid));
    if (gx < 0 || gy < 0 || gx >= kGrid || gy >= kGrid) continue;
    occ[gy * kGrid + gx] += 1;
    dep[gy * kGrid + gx] += w;
  }
  const double np = static_cast<double>(obs.points_W.size());
  for (int i = 0; i < kGrid * kGrid; ++i) {
    obs.features[i] = static_cast<float>(occ[i] / np * kGrid * kGrid / 4.0);
    obs.features[kGrid * kGrid + i] = static_cast<float>(occ[i] > 0 ? dep[i] / occ[i] * 20.0 : 0.0);
  }
  Eigen::Matrix3d axes;
  Vector3d sd;
  pca(obs.points_W, obs.centroid_W, axes, sd);
  // orient the least axis (the surface normal) towards the camera, the others upwards
  if (axes.col(2).dot(f.v) > 0) axes.col(2) = -axes.col(2);
  for (int i = 0; i < 2; ++i)
    if (axes.col(i).z() < 0) axes.col(i) = -axes.col(i);
  float* g = obs.features.data() + 2 * kGrid * kGrid;
  int k = 0;
  for (int i = 0; i < 3; ++i) g[k++] = static_cast<float>(sd[i] * 20.0);
  for (int i = 0; i < 3; ++i) g[k++] = static_cast<float>(axes.col(i).z());
  g[k++] = static_cast<float>(axes.col(2).dot(-f.v));
  g[k++] = static_cast<float>(m3 / np / std::pow(std::max(m2u / np, 1e-9), 1.5));
  g[k++] = static_cast<float>(m3r / np / std::pow(std::max(m2r / np, 1e-9), 1.5));
  // the outline: solidity, and how far the farthest point reaches from the centroid
  obs.mask(obs.box).copyTo(outline);  // findContours may change its input
  cv::findContours(outline, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double solidity = 0;
  // the hand's outline: its longest contour (none when the mask is empty)
  const std::vector<cv::Point>* outer =
      contours.empty() ? nullptr
                       : &*std::max_element(contours.begin(), contours.end(),
                                            [](const auto& x, const auto& y) { return x.size() < y.size(); });
  if (outer) {
    const std::vector<cv::Point>& ct = *outer;
    cv::convexHull(ct, hull);
    const double ha = cv::contourArea(hull);
    solidity = ha > 0 ? cv::contourArea(ct) / ha : 0;
  }
  g[k++] = static_cast<float>(solidity);
  // what hides the hand: the share of its pixels completed behind a known occluder, the share
  // of its outline that borders one not behind the hand (within 2 pixels) or the image's edge,
  // and that outline's mean direction from the centroid across the line of sight (right, up;
  // none: 0, 0). A hand half behind the leg Robin holds is short on that side because it is
  // hidden, not because its fingers are curled
  // (VisionOccluders.TheFeaturesTellWhereAKnownOccluderHidesTheHand)
  double hidden_share = 0, hidden_right = 0, hidden_up = 0;
  if (outer) {
    const std::vector<cv::Point>& ct = *outer;
    const float far = static_cast<float>(z_ref + kInFront);
    int bordered = 0;
    Vector3d dir = Vector3d::Zero();
    for (const cv::Point& q0 : ct) {
      const cv::Point q = q0 + obs.box.tl();
      bool hidden = q.x < 2 || q.y < 2 || q.x >= obs.mask.cols - 2 || q.y >= obs.mask.rows - 2;
      for (int dr = -2; dr <= 2 && !hidden && !occluders.empty(); ++dr)
        for (int dc = -2; dc <= 2 && !hidden; ++dc) {
          const float o = occluders.at<float>(q.y + dr, q.x + dc);
          hidden = o > 0.0f && o < far;
        }
      if (!hidden) continue;
      ++bordered;
      dir += cam.unproject(q.x, q.y, z_ref) - f.c;
    }
    hidden_share = ct.empty() ? 0.0 : static_cast<double>(bordered) / static_cast<double>(ct.size());
    if (bordered > 0) {
      const double a = dir.dot(f.right), b = dir.dot(f.up), n = std::hypot(a, b);
      if (n > 0) hidden_right = a / n, hidden_up = b / n;
    }
  }
  g[k++] = static_cast<float>(obs.pixels > 0 ? static_cast<double>(obs.completed) / obs.pixels : 0.0);
  g[k++] = static_cast<float>(hidden_share);
  g[k++] = static_cast<float>(hidden_right);
  g[k++] = static_cast<float>(hidden_up);
  double reach = 0, reach_up = 0, reach_down = 0;
  for (const Vector3d& p : obs.points_W) {
    const Vector3d d = p - f.c;
    reach = std::max(reach, d.norm());
    reach_up = std::max(reach_up, d.dot(f.up));
    reach_down = std::max(reach_down, -d.dot(f.up));
  }
  g[k++] = static_cast<float>(reach * 10.0);
  g[k++] = static_cast<float>(reach_up * 10.0);
  g[k++] = static_cast<float>(reach_down * 10.0);
  g[k++] = static_cast<float>(obs.pixels * (z_ref / cam.fx) * (z_ref / cam.fy) * 100.0);
  g[k++] = static_cast<float>((obs.centroid_W.z() - opt.table_height) * 2.0);
  g[k++] = static_cast<float>(obs.box.width > 0 ? double(obs.box.height) / obs.box.width : 0);
  // the fingers: from the palm's core (the mask's innermost pixel, its distance to the outline
  // the palm's radius), how far the hand reaches in each of kRays directions across the line
  // of sight, in palm radii (an extended finger reaches far in its direction, a fist nowhere)
  const cv::Rect dt_box = (obs.box - cv::Point(2, 2) + cv::Size(4, 4)) &
                          cv::Rect(0, 0, obs.mask.cols, obs.mask.rows);
  // over the hand's box grown by 2 pixels, all zero outside the hand: the 5x5 mask's steps
  // reach 2 pixels, so every pixel's nearest zero lies within, as over the frame
  cv::Mat dist = dt(cv::Rect(0, 0, dt_box.width, dt_box.height));
  cv::distanceTransform(obs.mask(dt_box), dist, cv::DIST_L2, 5);
  double inside = 0;
  cv::Point in;
  cv::minMaxLoc(dist, nullptr, &inside, nullptr, &in);
  in += dt_box.tl();
  obs.core = in;
  const float zi = z.at<float>(in.y, in.x);
  const double zc = zi > 0 ? zi : z_ref;
  const Vector3d core = cam.unproject(in.x, in.y, zc);
  obs.core_W = core;
  const double palm = std::max(inside * zc / cam.fx, 1e-3);
  std::array<double, kRays> ray{};
  for (const Vector3d& p : obs.points_W) {
    const Vector3d d = p - core;
    const double a = d.dot(f.right), b = d.dot(f.up);
    const double ang = std::atan2(b, a);  // -pi..pi, 0 to the right, pi/2 up
    const int bin = std::clamp(static_cast<int>(std::floor((ang + M_PI) / (2 * M_PI) * kRays)), 0,
                               kRays - 1);
    ray[bin] = std::max(ray[bin], std::hypot(a, b));
  }
  for (int i = 0; i < kRays; ++i) g[k++] = static_cast<float>(ray[i] / palm);
  g[k++] = static_cast<float>(palm * 20.0);
  g[k++] = static_cast<float>((core - f.c).dot(f.right) / palm);
  g[k++] = static_cast<float>((core - f.c).dot(f.up) / palm);
}

}  // namespace vision::detail
