#include "app/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "app/sweep.h"

namespace app {

double t_quantile_975(int df) {
  static const double kTable[] = {12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836,
                                  2.446911851,  2.364624252, 2.306004135, 2.262157163, 2.228138852,
                                  2.200985160,  2.178812830, 2.160368656, 2.144786688, 2.131449546,
                                  2.119905299,  2.109815578, 2.100922040, 2.093024054, 2.085963447,
                                  2.079613845,  2.073873068, 2.068657610, 2.063898562, 2.059538553,
                                  2.055529439,  2.051830516, 2.048407142, 2.045229642, 2.042272456};
  if (df < 1) throw std::invalid_argument("t_quantile_975: df must be at least 1");
  if (df <= 30) return kTable[df - 1];
  // Cornish-Fisher expansion around the normal quantile
  const double z = 1.959963984540054, n = df;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

PairedDiff paired_diff(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("paired_diff: unequal sample sizes");
  PairedDiff p;
  p.n = static_cast<int>(x.size());
  std::vector<double> d(x.size());
  for (size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  mean_sd(d, p.mean, p.sd);
  p.lo = p.hi = p.mean;
  if (p.n >= 2) {
    const double half = t_quantile_975(p.n - 1) * p.sd / std::sqrt(static_cast<double>(p.n));
    p.lo = p.mean - half;
    p.hi = p.mean + half;
    p.has_ci = true;
  }
  return p;
}

std::string reference_method(const std::vector<std::string>& methods) {
  if (std::find(methods.begin(), methods.end(), "reactive") != methods.end()) return "reactive";
  return methods.empty() ? std::string() : methods.front();
}

std::vector<Comparison> compare(const SweepResult& r) {
  std::vector<std::string> methods;
  for (const auto& row : r.summary)
    if (std::find(methods.begin(), methods.end(), row.method) == methods.end())
      methods.push_back(row.method);
  const std::string ref = reference_method(methods);
  // each cell's episodes by repetition
  std::map<std::tuple<std::string, double, double>, std::map<int, const SweepEpisode*>> cells;
  for (const auto& e : r.episodes) cells[{e.method, e.detection_rate, e.noise_scale}][e.rep] = &e;
  std::vector<Comparison> out;
  for (const auto& row : r.summary) {
    Comparison c;
    c.method = row.method;
    c.vs = ref;
    c.detection_rate = row.detection_rate;
    c.noise_scale = row.noise_scale;
    const auto& mine = cells[{row.method, row.detection_rate, row.noise_scale}];
    const auto& theirs = cells[{ref, row.detection_rate, row.noise_scale}];
    std::vector<double> g, g_ref, a, a_ref;
    for (const auto& [rep, e] : mine) {
      const auto it = theirs.find(rep);
      if (it == theirs.end()) continue;  // only pairs on the same seed
      g.push_back(e->counters.gestures());
      g_ref.push_back(it->second->counters.gestures());
      a.push_back(e->counters.robot_actions());
      a_ref.push_back(it->second->counters.robot_actions());
    }
    c.gestures = paired_diff(g, g_ref);
    c.actions = paired_diff(a, a_ref);
    out.push_back(c);
  }
  return out;
}

void add_comparisons(nlohmann::json& summary, const std::vector<Comparison>& c) {
  if (summary.size() != c.size()) throw std::logic_error("add_comparisons: row count differs");
  auto round6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  auto ci = [&](const PairedDiff& p) -> nlohmann::json {
    if (!p.has_ci) return nullptr;
    return nlohmann::json::array({round6(p.lo), round6(p.hi)});
  };
  for (size_t i = 0; i < c.size(); ++i) {
    auto& row = summary[i];
    row["vs"] = c[i].vs;
    row["pairs"] = c[i].gestures.n;
    row["gestures_diff_mean"] = round6(c[i].gestures.mean);
    row["gestures_diff_ci95"] = ci(c[i].gestures);
    row["actions_diff_mean"] = round6(c[i].actions.mean);
    row["actions_diff_ci95"] = ci(c[i].actions);
  }
}

namespace {

std::string diff_cell(const PairedDiff& p) {
  char buf[96];
  if (p.has_ci)
    std::snprintf(buf, sizeof buf, "%+.2f [%+.2f, %+.2f]", p.mean, p.lo, p.hi);
  else
    std::snprintf(buf, sizeof buf, "%+.2f", p.mean);
  return buf;
}

}  // namespace

std::string comparison_md(const SweepResult& r, const std::vector<Comparison>& c) {
  std::ostringstream s;
  const std::string ref = c.empty() ? std::string() : c.front().vs;
  s << "# Paired comparison against " << ref << "\n\n"
    << "Every method met the same seeds in each condition (repetition r uses rep_seed(seed, r)), "
       "so each difference is taken episode by episode: method minus "
    << ref
    << ", mean and 95 % confidence interval (mean +- t_{0.975, n-1} sd / sqrt(n)). "
       "Negative: fewer than "
    << ref << ".\n";
  // one table per condition (in order of first appearance), its methods in the sweep's order
  std::vector<std::pair<double, double>> conditions;
  for (const auto& row : r.summary)
    if (std::find(conditions.begin(), conditions.end(),
                  std::pair{row.detection_rate, row.noise_scale}) == conditions.end())
      conditions.emplace_back(row.detection_rate, row.noise_scale);
  const bool by_noise = !conditions.empty() && conditions.front().second >= 0.0;
  for (const auto& condition : conditions) {
    s << "\n## " << condition_label(condition.first, condition.second) << "\n\n"
      << "| method | pairs | " << (by_noise ? "measured d | " : "") << "gestures | gestures - "
      << ref << " (95 % CI) | actions | actions - " << ref << " (95 % CI) | IE s | NT s | RAD |\n"
      << (by_noise ? "|---" : "") << "|---|---|---|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < c.size() && i < r.summary.size(); ++i) {
      const SummaryRow& row = r.summary[i];
      if (std::pair{row.detection_rate, row.noise_scale} != condition) continue;
      char cells[160];
      s << "| " << row.method << " | " << c[i].gestures.n << " | ";
      if (by_noise) {
        std::snprintf(cells, sizeof cells, "%.2f +- %.2f", row.measured_mean, row.measured_sd);
        s << cells << " | ";
      }
      std::snprintf(cells, sizeof cells, "%.2f", row.gestures_mean);
      s << cells << " | " << diff_cell(c[i].gestures) << " | ";
      std::snprintf(cells, sizeof cells, "%.2f", row.actions_mean);
      s << cells << " | " << diff_cell(c[i].actions) << " | ";
      std::snprintf(cells, sizeof cells, "%.1f | %.1f | %.3f", row.ie_mean, row.nt_mean,
                    row.rad_mean);
      s << cells << " |\n";
    }
  }
  return s.str();
}

}  // namespace app
