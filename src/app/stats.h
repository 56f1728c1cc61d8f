// Sweep statistics (issue 19, item 5): paired differences between methods that met the same
// seeds (rep r of every method at a rate uses rep_seed(seed, r)), with 95 % confidence
// intervals from Student's t: mean difference +- t_{0.975, n-1} * sd / sqrt(n).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace app {

struct SweepResult;

// t_{0.975, df}, the two-sided 95 % quantile of Student's t (df >= 1): a table to 30, then
// the Cornish-Fisher expansion (off by less than 1e-5 beyond 30)
double t_quantile_975(int df);

// the mean of x - y over pairs, its sample sd and 95 % confidence interval; with fewer than
// two pairs the interval is undefined (has_ci false)
struct PairedDiff {
  int n = 0;
  double mean = 0.0, sd = 0.0, lo = 0.0, hi = 0.0;
  bool has_ci = false;
};
PairedDiff paired_diff(const std::vector<double>& x, const std::vector<double>& y);

// one sweep cell against the reference method in the same condition (rate or noise scale),
// on the same repetitions
struct Comparison {
  std::string method, vs;
  double detection_rate = 0.0, noise_scale = -1.0;  // the condition (sweep.h)
  PairedDiff gestures, actions;
};
// the reference: reactive if the sweep has it, else its first method
std::string reference_method(const std::vector<std::string>& methods);
// one Comparison per summary row, in the same order
std::vector<Comparison> compare(const SweepResult& r);
// adds vs, gestures_diff_mean, gestures_diff_ci95 [lo, hi] (null with one repetition),
// actions_diff_mean and actions_diff_ci95 to summary.json's rows (same order as compare())
void add_comparisons(nlohmann::json& summary, const std::vector<Comparison>& c);
// comparison.md: a table per condition of the differences and of IE, NT and RAD
std::string comparison_md(const SweepResult& r, const std::vector<Comparison>& c);

}  // namespace app
