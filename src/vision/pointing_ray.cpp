// The pointing ray (docs/vision.md, the detector's step 7): the index finger's axis, fitted to
// the hand's points beyond the knuckles, from the palm's core out through the fingertip.
#include <algorithm>
#include <array>
#include <cmath>

#include "vision/detector_model.h"

namespace vision::detail {

using Eigen::Vector3d;

namespace {

// a fingertip lies at least this far from the palm's core (a 0.19 m hand's index tip is about
// 0.1 m from it; a curled finger's knuckles are within 0.06 m)
constexpr double kFingerReach = 0.075;
// the stretch before a tip whose width tells a finger from the forearm: from 4 to 1 cm short
// of the tip
constexpr double kSlabFrom = 0.04, kSlabTo = 0.01;
// a finger's points lie within a finger's radius of its axis (about 0.8 cm; 1.5 with the
// depth noise and the line drawn to the tip's surface, not its axis); a forearm's, across its
// 5 to 7 cm; points farther than kAside are another part of the hand (the thumb)
constexpr double kFingerHalfWidth = 0.015, kAside = 0.05;
// at least this share of the stretch's points within kFingerHalfWidth: a finger
constexpr double kFingerShare = 0.75;
constexpr int kBins = 16;  // directions across the line of sight in which a tip is looked for

// whether the hand's points just short of `tip` (seen from `core`) form a finger: a thin
// protrusion, not the end of a forearm that the skin test kept with the hand
bool finger_like(const std::vector<Vector3d>& pts, const Vector3d& core, const Vector3d& tip) {
  const double reach = (tip - core).norm();
  const Vector3d d = (tip - core) / reach;
  int near = 0, all = 0;
  for (const Vector3d& p : pts) {
    const Vector3d q = p - core;
    const double along = q.dot(d);
    if (along < reach - kSlabFrom || along > reach - kSlabTo) continue;
    const double off = (q - along * d).norm();
    if (off >= kAside) continue;
    ++all;
    if (off < kFingerHalfWidth) ++near;
  }
  return all >= 4 && near >= kFingerShare * all;
}

}  // namespace

std::optional<PointingRay> pointing_ray(const std::vector<Vector3d>& pts, const Vector3d& core,
                                        const Frame3& f, const Vector3d& camera_W,
                                        std::vector<Vector3d>& finger_pts) {
  // the tip: of the farthest points from the core in each direction across the line of sight,
  // below the core, the farthest that ends a finger; none such (a finger seen end on): the
  // farthest of those; none below the core: the farthest of all. The farthest point alone is
  // the forearm's end when a sleeve of skin's colours, or a bare arm, is in the hand's mask
  // (the wrist cut keeps up to 0.21 m of it). Every target is on the table, below the hand: a
  // ray that does not descend meets none (a forearm held up, or receding from the camera
  // towards the user's shoulder, which is thin where it is seen edge on)
  std::array<int, kBins> far{};
  std::array<double, kBins> far_r{};
  far.fill(-1);
  int farthest = -1;
  double farthest_r = 0;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const Vector3d q = pts[i] - core;
    const double r = q.norm();
    if (r > farthest_r) farthest = i, farthest_r = r;
    if (r <= kFingerReach || q.z() >= 0) continue;
    const double a = std::atan2(q.dot(f.up), q.dot(f.right));
    const int b = std::clamp(static_cast<int>((a + M_PI) / (2 * M_PI) * kBins), 0, kBins - 1);
    if (r > far_r[b]) far[b] = i, far_r[b] = r;
  }
  if (farthest < 0 || farthest_r <= kFingerReach) return std::nullopt;
  std::array<int, kBins> order;
  for (int b = 0; b < kBins; ++b) order[b] = b;
  std::sort(order.begin(), order.end(), [&](int x, int y) { return far_r[x] > far_r[y]; });
  Vector3d tip = far[order[0]] >= 0 ? pts[far[order[0]]] : pts[farthest];
  for (int b : order) {
    if (far[b] < 0) break;
    if (finger_like(pts, core, pts[far[b]])) {
      tip = pts[far[b]];
      break;
    }
  }
  // the line from the core to the tip, refitted four times (PCA) to the points near it beyond
  // the knuckles
  Vector3d o = core, d = (tip - core).normalized();
  std::size_t used = 0;
  for (int it = 0; it < 4; ++it) {
    const double tol = it == 0 ? 0.02 : 0.012;
    finger_pts.clear();
    Vector3d fs = Vector3d::Zero();
    for (const Vector3d& p : pts) {
      const double along = (p - core).dot(d);
      const Vector3d off = (p - o) - (p - o).dot(d) * d;
      if (along >= 0.045 && off.norm() < tol) {
        finger_pts.push_back(p);
        fs += p;
      }
    }
    if (finger_pts.size() < 8) break;
    const Vector3d fc = fs / static_cast<double>(finger_pts.size());
    Eigen::Matrix3d axes;
    Vector3d sd;
    pca(finger_pts, fc, axes, sd);
    Vector3d nd = axes.col(0);
    if (nd.dot(d) < 0) nd = -nd;
    d = nd;
    o = fc;
    used = finger_pts.size();
  }
  if (used < 8) return std::nullopt;
  PointingRay ray;
  ray.dir_W = d.normalized();
  // the surface seen lies about a finger's radius in front of the finger's axis
  const Vector3d toward = (o - camera_W).normalized();
  ray.origin_W = o + 0.008 * (toward - toward.dot(ray.dir_W) * ray.dir_W);
  return ray;
}

}  // namespace vision::detail
