// Tie-breaks. Every choice among equally good options goes through a Chooser: the episode's
// seeded one in runs, a scripted one in the table-1 replay test.
#pragma once

#include <vector>

#include "pil/rng.h"

namespace pil {

enum class ChoiceKind { action, prediction, correction };

class Chooser {
 public:
  virtual ~Chooser() = default;
  // picks one of `tied` (never empty, ascending indices) for a choice of `kind`
  virtual int pick(const std::vector<int>& tied, ChoiceKind kind) = 0;
};

// uniform among the tied options, from a seeded stream
class RngChooser final : public Chooser {
 public:
  explicit RngChooser(Rng rng) : rng_(rng) {}
  int pick(const std::vector<int>& tied, ChoiceKind) override {
    return tied.size() == 1 ? tied[0] : tied[rng_.below(tied.size())];
  }

 private:
  Rng rng_;
};

// the indices whose value is the maximum among those in `mask` (relative tolerance 1e-12)
template <class Pred>
std::vector<int> argmax_set(const std::vector<double>& v, Pred in_mask) {
  std::vector<int> best;
  double m = 0.0;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (!in_mask(i)) continue;
    if (best.empty() || v[i] > m + 1e-12) {
      best.assign(1, i);
      m = v[i];
    } else if (v[i] >= m - 1e-12) {
      best.push_back(i);
    }
  }
  return best;
}

}  // namespace pil
