// The accuracy of the gesture detector against the head camera's sensor noise scale
// (pilsim eval-detector --noise-scale 0,0.5,1,...): one line per gesture and the overall one.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vision/gesture_detector.h"

namespace app {

struct SweepPoint {
  double scale = 0;
  double overall = 0;                           // share detected as shown
  std::array<double, vision::kGestures> per_class{};
};

// the plot as PNG bytes; `set` names the data set in the title. Throws InputError when the
// image cannot be encoded.
std::string noise_sweep_png(const std::vector<SweepPoint>& points, const std::string& set);

}  // namespace app
