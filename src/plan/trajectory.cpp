#include "plan/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace plan {

namespace {

// the limits of the path parameter u of a straight move dq: the joint that needs the most
// time sets them
void parameter_limits(const Eigen::VectorXd& dq, const Eigen::VectorXd& vmax,
                      const Eigen::VectorXd& amax, double& v, double& a) {
  v = a = std::numeric_limits<double>::infinity();
  for (int i = 0; i < dq.size(); ++i) {
    const double d = std::abs(dq[i]);
    if (d == 0.0) continue;
    v = std::min(v, vmax[i] / d);
    a = std::min(a, amax[i] / d);
  }
}

}  // namespace

double TimedPath::segment_time(const Eigen::VectorXd& dq, const Eigen::VectorXd& vmax,
                               const Eigen::VectorXd& amax) {
  double v, a;
  parameter_limits(dq, vmax, amax, v, a);
  if (!std::isfinite(v)) return 0.0;                // no motion
  if (v * v >= a) return 2.0 * std::sqrt(1.0 / a);  // a triangle: full speed is never reached
  return 1.0 / v + v / a;
}

TimedPath::TimedPath(const std::vector<Eigen::VectorXd>& path, Eigen::VectorXd vmax,
                     Eigen::VectorXd amax)
    : vmax_(std::move(vmax)), amax_(std::move(amax)) {
  if (path.empty()) throw std::invalid_argument("TimedPath: an empty path");
  const auto n = vmax_.size();
  if (amax_.size() != n) throw std::invalid_argument("TimedPath: one limit per joint");
  for (int i = 0; i < n; ++i)
    if (!(vmax_[i] > 0.0) || !(amax_[i] > 0.0))
      throw std::invalid_argument("TimedPath: limits must be > 0");
  for (const auto& q : path) {
    if (q.size() != n) throw std::invalid_argument("TimedPath: one value per joint");
    if (points_.empty() || (q - points_.back()).cwiseAbs().maxCoeff() > 1e-12) points_.push_back(q);
  }
  double t = 0.0;
  for (size_t k = 1; k < points_.size(); ++k) {
    Segment s;
    s.q0 = points_[k - 1];
    s.dq = points_[k] - points_[k - 1];
    s.t0 = t;
    double v, a;
    parameter_limits(s.dq, vmax_, amax_, v, a);
    s.a = a;
    if (v * v >= a) {  // a triangle
      s.ta = std::sqrt(1.0 / a);
      s.v = a * s.ta;
      s.T = 2.0 * s.ta;
    } else {
      s.ta = v / a;
      s.v = v;
      s.T = 1.0 / v + v / a;
    }
    t += s.T;
    segments_.push_back(s);
  }
  duration_ = t;
}

double TimedPath::arrival(int k) const {
  if (k <= 0) return 0.0;
  const auto& s = segments_.at(static_cast<size_t>(k - 1));
  return s.t0 + s.T;
}

std::vector<Eigen::VectorXd> TimedPath::remaining(double t) const {
  std::vector<Eigen::VectorXd> rest{sample(t).q};
  for (size_t k = 1; k < points_.size(); ++k)
    if (arrival(static_cast<int>(k)) > t) rest.push_back(points_[k]);
  return rest;
}

int TimedPath::segment_at(double t) const {
  // the last segment that has begun by t
  int k = 0;
  while (k + 1 < static_cast<int>(segments_.size()) && segments_[k + 1].t0 <= t) ++k;
  return k;
}

void TimedPath::profile(const Segment& s, double t, double& u, double& ud, double& udd) {
  t = std::clamp(t, 0.0, s.T);
  if (t < s.ta) {
    u = 0.5 * s.a * t * t;
    ud = s.a * t;
    udd = s.a;
  } else if (t <= s.T - s.ta) {
    u = 0.5 * s.a * s.ta * s.ta + s.v * (t - s.ta);
    ud = s.v;
    udd = 0.0;
  } else {
    const double r = s.T - t;
    u = 1.0 - 0.5 * s.a * r * r;
    ud = s.a * r;
    udd = -s.a;
  }
  if (t >= s.T) {  // exactly at the end, at rest
    u = 1.0;
    ud = udd = 0.0;
  }
}

TrajectorySample TimedPath::at(const Segment& s, double u, double ud, double udd) const {
  return {s.q0 + s.dq * u, s.dq * ud, s.dq * udd};
}

TrajectorySample TimedPath::sample(double t) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(vmax_.size());
  if (segments_.empty()) return {points_.front(), zero, zero};
  t = std::clamp(t, 0.0, duration_);
  const Segment& s = segments_[segment_at(t)];
  double u, ud, udd;
  profile(s, t - s.t0, u, ud, udd);
  return at(s, u, ud, udd);
}

double TimedPath::braking_time(double t_brake) const {
  if (segments_.empty()) return 0.0;
  t_brake = std::clamp(t_brake, 0.0, duration_);
  const Segment& s = segments_[segment_at(t_brake)];
  double u, ud, udd;
  profile(s, t_brake - s.t0, u, ud, udd);
  return ud / s.a;
}

TrajectorySample TimedPath::braking(double t_brake, double tau) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(vmax_.size());
  if (segments_.empty()) return {points_.front(), zero, zero};
  t_brake = std::clamp(t_brake, 0.0, duration_);
  const Segment& s = segments_[segment_at(t_brake)];
  double u0, ud0, udd0;
  profile(s, t_brake - s.t0, u0, ud0, udd0);
  const double tb = ud0 / s.a;
  if (tau >= tb) {
    const double u = std::min(1.0, u0 + ud0 * tb - 0.5 * s.a * tb * tb);
    return at(s, u, 0.0, 0.0);
  }
  tau = std::max(tau, 0.0);
  return at(s, u0 + ud0 * tau - 0.5 * s.a * tau * tau, ud0 - s.a * tau, -s.a);
}

}  // namespace plan
