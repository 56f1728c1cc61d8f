#include "pil/anticipation.h"

#include <algorithm>

namespace pil {

std::vector<double> conditional(const AssociationTable& table, const State& s, bool use_g,
                                bool use_a, bool use_h) {
  const int na = table.num_actions();
  std::vector<double> counts(na, 0.0);
  double total = 0.0;

  // sum T over every row whose chosen attributes equal those of s
  for (int g = 0; g < table.num_gestures(); ++g) {
    if (use_g && g != s.g) continue;
    for (int a = 0; a < na; ++a) {
      if (use_a && a != s.a) continue;
      for (int h = 0; h < table.num_hand_states(); ++h) {
        if (use_h && h != s.h) continue;
        for (int x = 0; x < na; ++x) {
          const double c = static_cast<double>(table.raw_count(g, a, h, x));
          counts[x] += c;
          total += c;
        }
      }
    }
  }

  // no matching observations: uniform (section 3.2)
  if (total == 0.0) return std::vector<double>(na, 1.0 / na);
  for (double& c : counts) c /= total;
  return counts;
}

std::vector<double> anticipate(const AssociationTable& table, const State& s) {
  // the three singles (equation 5) and the three pairs (equation 6), never all three
  static constexpr bool kSets[6][3] = {{true, false, false}, {false, true, false},
                                       {false, false, true}, {true, true, false},
                                       {true, false, true},  {false, true, true}};
  std::vector<double> q(table.num_actions(), 0.0);
  for (const auto& set : kSets) {
    const std::vector<double> p = conditional(table, s, set[0], set[1], set[2]);
    // equation 7: the maximum over all six
    for (size_t x = 0; x < q.size(); ++x) q[x] = std::max(q[x], p[x]);
  }
  return q;
}

}  // namespace pil
