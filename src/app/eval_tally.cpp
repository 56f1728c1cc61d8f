// eval-detector's tally (app/eval_tally.h): per-class accuracy, the confusion matrix, the
// pointing and palm errors and the detector's time, as JSON and as text.
#include "app/eval_tally.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "app/gesture_scene.h"

namespace app {

using nlohmann::json;

void EvalTally::add(int shown, const vision::HandDetection& d, const perception::GestureTruth& t,
                    double secs, double visible) {
  const int col = d.gesture >= 0 ? d.gesture : vision::kGestures;
  confusion.at(shown).at(col) += 1;
  if (visible >= kHandSeen) confusion_seen.at(shown).at(col) += 1;
  std::size_t band = 0;
  while (band + 1 < kSeenBands.size() && visible >= kSeenBands[band + 1]) ++band;
  seen_shown[band].at(shown) += 1;
  if (d.gesture == shown) seen_read[band][shown] += 1;
  seconds.push_back(secs);
  if (shown == vision::kPointing && t.target) {
    target_distance_m.push_back((*t.target - t.palm_W).norm());
    if (d.gesture == vision::kPointing) {
      // a ray that misses the table counts as 1 m off
      pointing_error_m.push_back(aim_error(d, t).value_or(1.0));
    }
  }
  if (shown == vision::kGiveMe && d.gesture == vision::kGiveMe)
    palm_error_m.push_back((d.palm_W - t.palm_W).norm());
}

namespace {
double class_accuracy(const EvalTally::Confusion& c, int g) {
  int n = 0;
  for (int v : c.at(g)) n += v;
  return n ? static_cast<double>(c[g][g]) / n : 0.0;
}
int class_count(const EvalTally::Confusion& c, int g) {
  int n = 0;
  for (int v : c.at(g)) n += v;
  return n;
}
}  // namespace

double EvalTally::accuracy(int g) const { return class_accuracy(confusion, g); }
double EvalTally::accuracy_seen(int g) const { return class_accuracy(confusion_seen, g); }

double EvalTally::rays_on_target(double radius) const {
  if (pointing_error_m.empty()) return 0.0;
  const auto on = std::count_if(pointing_error_m.begin(), pointing_error_m.end(),
                                [&](double e) { return e <= radius; });
  return static_cast<double>(on) / static_cast<double>(pointing_error_m.size());
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(x);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (x - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

json EvalTally::json() const {
  nlohmann::json j;
  int total = 0, right = 0, total_seen = 0, right_seen = 0;
  nlohmann::json per = nlohmann::json::object(), conf = nlohmann::json::array();
  nlohmann::json per_seen = nlohmann::json::object();
  for (int g = 0; g < vision::kGestures; ++g) {
    const int n = class_count(confusion, g), ns = class_count(confusion_seen, g);
    total += n;
    right += confusion[g][g];
    total_seen += ns;
    right_seen += confusion_seen[g][g];
    per[vision::gesture_name(g)] = {{"n", n}, {"accuracy", accuracy(g)}};
    per_seen[vision::gesture_name(g)] = {{"n", ns}, {"accuracy", accuracy_seen(g)}};
    conf.push_back(confusion[g]);
  }
  j["samples"] = total;
  j["accuracy"] = total ? static_cast<double>(right) / total : 0.0;
  j["per_class"] = per;
  // the views with at least kHandSeen of the hand seen
  j["hand_seen"] = {{"min_share", kHandSeen},
                    {"samples", total_seen},
                    {"accuracy", total_seen ? static_cast<double>(right_seen) / total_seen : 0.0},
                    {"per_class", per_seen}};
  nlohmann::json bands = nlohmann::json::array();
  for (std::size_t b = 0; b < kSeenBands.size(); ++b) {
    nlohmann::json pc = nlohmann::json::object();
    int n = 0, r = 0;
    for (int g = 0; g < vision::kGestures; ++g) {
      pc[vision::gesture_name(g)] = {{"n", seen_shown[b][g]}, {"read", seen_read[b][g]}};
      n += seen_shown[b][g];
      r += seen_read[b][g];
    }
    bands.push_back({{"from", kSeenBands[b]},
                     {"to", b + 1 < kSeenBands.size() ? kSeenBands[b + 1] : 1.0},
                     {"samples", n},
                     {"read", r},
                     {"per_class", pc}});
  }
  j["by_seen"] = bands;
  nlohmann::json cols = nlohmann::json::array();
  for (int g = 0; g < vision::kGestures; ++g) cols.push_back(vision::gesture_name(g));
  cols.push_back("none");
  j["confusion"] = {{"rows", "shown"}, {"columns", cols}, {"counts", conf}};
  j["pointing_error_m"] = {{"n", pointing_error_m.size()},
                           {"median", quantile(pointing_error_m, 0.5)},
                           {"p95", quantile(pointing_error_m, 0.95)},
                           {"max", quantile(pointing_error_m, 1.0)},
                           {"within_12cm", rays_on_target()},
                           {"median_target_distance", quantile(target_distance_m, 0.5)}};
  j["palm_error_m"] = {{"n", palm_error_m.size()},
                       {"median", quantile(palm_error_m, 0.5)},
                       {"p95", quantile(palm_error_m, 0.95)}};
  j["detect_ms"] = {{"median", 1e3 * quantile(seconds, 0.5)},
                    {"p95", 1e3 * quantile(seconds, 0.95)}};
  return j;
}

std::string EvalTally::text() const {
  std::ostringstream o;
  o << std::fixed;
  for (int g = 0; g < vision::kGestures; ++g) {
    const int n = class_count(confusion, g), ns = class_count(confusion_seen, g);
    o << "  " << std::left << std::setw(11) << vision::gesture_name(g) << std::right
      << std::setprecision(1) << std::setw(6) << 100.0 * accuracy(g) << " %  (" << confusion[g][g]
      << "/" << n << ");  hand at least half seen " << std::setw(5) << 100.0 * accuracy_seen(g)
      << " %  (" << confusion_seen[g][g] << "/" << ns << ")\n";
  }
  o << "  read as shown, by the share of the hand seen:";
  for (std::size_t b = 0; b < kSeenBands.size(); ++b) {
    int n = 0, r = 0;
    for (int g = 0; g < vision::kGestures; ++g) n += seen_shown[b][g], r += seen_read[b][g];
    o << (b ? "; " : " ") << std::setprecision(0) << 100 * kSeenBands[b] << " to "
      << 100 * (b + 1 < kSeenBands.size() ? kSeenBands[b + 1] : 1.0) << " %: " << r << "/" << n;
  }
  o << "\n";
  o << "  confusion (rows shown, columns detected):\n  " << std::setw(11) << "";
  for (int g = 0; g <= vision::kGestures; ++g) o << std::setw(11) << vision::gesture_name(g);
  o << "\n";
  for (int g = 0; g < vision::kGestures; ++g) {
    o << "  " << std::left << std::setw(11) << vision::gesture_name(g) << std::right;
    for (int v : confusion[g]) o << std::setw(11) << v;
    o << "\n";
  }
  o << std::setprecision(1) << "  pointing-target error: median "
    << 100 * quantile(pointing_error_m, 0.5) << " cm, p95 "
    << 100 * quantile(pointing_error_m, 0.95) << " cm (" << pointing_error_m.size()
    << " rays; targets a median " << std::setprecision(2) << quantile(target_distance_m, 0.5)
    << " m from the palm); within 12 cm of the target " << std::setprecision(1)
    << 100 * rays_on_target() << " %\n"
    << std::setprecision(1) << "  palm error (give_me): median "
    << 100 * quantile(palm_error_m, 0.5) << " cm, p95 " << 100 * quantile(palm_error_m, 0.95)
    << " cm\n"
    << std::setprecision(2) << "  detector time per frame: median " << 1e3 * quantile(seconds, 0.5)
    << " ms, p95 " << 1e3 * quantile(seconds, 0.95) << " ms\n";
  return o.str();
}

}  // namespace app
