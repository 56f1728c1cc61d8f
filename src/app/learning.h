// Learning curves (issue 19, item 4): what an episode spent on each leg it delivered, from
// its trace rows, and a sweep's mean curve per method and detection rate.
#pragma once

#include <string>
#include <vector>

#include "loop/episode.h"

namespace app {

// the trace rows that led to one delivery (or the undelivered remainder after the last one)
struct LegCounts {
  int leg = 0;                   // 1 for the first leg delivered, 2 for the second, ...
  int leg_id = -1;               // the leg's own number ("delivered leg N"); -1: remainder
  bool delivered = false;        // false only for the remainder row
  int rows = 0;                  // announced candidates (one action gaze each)
  int instruction_gestures = 0;  // instruction attempts detected or not (DetectedSign.kind)
  int feedback_gestures = 0;     // thumb attempts
  int rejections = 0;            // rows that were not ok
  int manipulations = 0;         // executed actions (ok rows that did not fail)
  int predictions_used = 0;      // rows that went on from a predicted gesture
  int predictions_rejected = 0;  // of those, not ok
  int gestures() const { return instruction_gestures + feedback_gestures; }
  // adds the counts of `o` (not leg, leg_id, delivered): a sum over legs
  LegCounts& operator+=(const LegCounts& o);
};

// one LegCounts per delivered leg in order of delivery, plus a last one for the rows after
// the last delivery, if any
std::vector<LegCounts> learning_curve(const std::vector<loop::TraceRow>& trace);
// run's learning.csv
std::string learning_csv(const std::vector<LegCounts>& legs);

// the mean over a sweep cell's episodes of what they spent on leg `leg` (delivered legs only)
struct MeanLeg {
  std::string method;
  double detection_rate = 0.0, noise_scale = -1.0;  // the cell's condition (sweep.h)
  int leg = 0;
  int episodes = 0;  // episodes of the cell that delivered this many legs
  double gestures = 0.0, instruction_gestures = 0.0, feedback_gestures = 0.0;
  double rejections = 0.0, predictions_used = 0.0, predictions_rejected = 0.0;
  double rows = 0.0;
};

struct SweepResult;
// the mean curves of every (method, condition) cell, in the sweep's order, legs in order
std::vector<MeanLeg> mean_curves(const SweepResult& r);
// sweep's learning.csv
std::string mean_curves_csv(const std::vector<MeanLeg>& curves);

}  // namespace app
