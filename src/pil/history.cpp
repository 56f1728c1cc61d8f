#include "pil/history.h"

#include <stdexcept>

namespace pil {

History::History(int num_gestures, int num_actions, int num_hand_states)
    : ng_(num_gestures), na_(num_actions), nh_(num_hand_states) {
  n_.assign(static_cast<size_t>(ng_) * na_ * nh_ * na_ * ng_, 0);
}

void History::record(const State& s, int a_next, int g_next) {
  n_[index(s, a_next, g_next)] += 1;
  size_ += 1;
}

std::int64_t History::total(const State& s, int a_next) const {
  std::int64_t sum = 0;
  for (int g = 0; g < ng_; ++g) sum += count(s, a_next, g);
  return sum;
}

std::vector<double> History::gesture_probabilities(const State& s, int a_next) const {
  const std::int64_t sum = total(s, a_next);
  if (sum == 0) return {};
  std::vector<double> p(ng_);
  for (int g = 0; g < ng_; ++g)
    p[g] = static_cast<double>(count(s, a_next, g)) / static_cast<double>(sum);
  return p;
}

void History::set_raw(const State& s, int a_next, int g, std::int64_t n) {
  if (n < 0) throw std::invalid_argument("History: counts must not be negative");
  size_ += n - n_[index(s, a_next, g)];
  n_[index(s, a_next, g)] = n;
}

}  // namespace pil
