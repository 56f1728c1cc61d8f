// eval-detector's tally of a dataset (app/dataset_cmd.h): each class's accuracy over all
// views and over those with the hand at least half seen, the confusion matrix, the pointing
// ray's and the give_me palm's errors and the detector's time (docs/vision.md).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/gesture_view.h"
#include "vision/gesture_detector.h"

namespace app {

// how far (m, on the table) a pointing ray's table point may lie from its target for the robot
// to take that target (perception::CameraPerceptionOptions::target_radius_m's default)
inline constexpr double kTargetRadius = 0.12;

// how far (m) from the target a pointing reading's ray meets the table (t.target is set);
// nullopt where the ray meets no table
inline std::optional<double> aim_error(const vision::HandDetection& d,
                                       const perception::GestureTruth& t) {
  if (!d.table_point_W || !t.target) return std::nullopt;
  return (*d.table_point_W - *t.target).norm();
}

// the tally of an evaluation
struct EvalTally {
  using Confusion = std::array<std::array<int, vision::kGestures + 1>, vision::kGestures>;
  // rows: the shown gesture; columns: the detected one, the last "none" (discarded or no hand)
  Confusion confusion{};
  // the same over the views with at least kHandSeen of the hand seen
  Confusion confusion_seen{};
  // by the share of the hand seen, in the bands kSeenBands (from each to the next, the last to
  // 1): each class's views and those read as shown. Where the misses are: most views with
  // under a quarter of the hand seen (hidden by Robin's arm or the leg it holds) are not read
  static constexpr std::array<double, 4> kSeenBands{0.0, 0.1, 0.25, 0.5};
  std::array<std::array<int, vision::kGestures>, kSeenBands.size()> seen_shown{}, seen_read{};
  std::vector<double> pointing_error_m;   // table point to target, pointing detected as such
  std::vector<double> palm_error_m;       // give_me detected as such
  std::vector<double> target_distance_m;  // palm to target of the pointing samples
  std::vector<double> seconds;            // detector time per frame
  // visible: the share of the hand's pixels seen (1 where the dataset does not say)
  void add(int shown, const vision::HandDetection& d, const perception::GestureTruth& t,
           double seconds, double visible = 1.0);
  double accuracy(int g) const;       // detected as itself / shown
  double accuracy_seen(int g) const;  // the same, of the views with the hand seen
  // the share of the rays of pointing detected as such whose table point lies within
  // `radius` of the target: those the robot takes for the target aimed at
  // (camera_perception.h's target_radius_m, 0.12 m); 0 when there are none
  double rays_on_target(double radius = kTargetRadius) const;
  nlohmann::json json() const;
  std::string text() const;
};

// the median and the p-th quantile (p in [0, 1]) of values (0 when empty)
double quantile(std::vector<double> v, double p);

}  // namespace app
