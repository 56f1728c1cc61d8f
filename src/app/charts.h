// The sweep's other figures (issue 19): learning.png, the mean learning curves, and
// figure4_bars.png, a bar chart for a sweep with a single detection rate. Drawn with OpenCV
// in figure4.png's style (plot.h).
#pragma once

#include <string>
#include <vector>

#include "app/figure.h"
#include "app/learning.h"

namespace app {

// one panel per detection rate (in increasing order): the mean number of user gestures per
// leg against the leg index (in order of delivery), one coloured line per method, and a
// legend. Returns false (and writes nothing) when there is nothing to draw or the image
// cannot be written.
bool write_learning_png(const std::string& path, const std::vector<MeanLeg>& curves);

// two panels, user gestures (left) and robot actions (right): one bar per method (in the
// order of `rows`) at its mean with a +-1 sd error bar, the method's name under it
bool write_figure4_bars(const std::string& path, const std::vector<SummaryRow>& rows);

}  // namespace app
