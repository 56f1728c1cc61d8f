// The history of executed steps that module 3 (section 3.3) predicts and corrects from:
// for every executed (s_t, a_{t+1}) it counts which gesture g_{t+1} followed.
#pragma once

#include <cstdint>
#include <vector>

#include "pil/vocabulary.h"

namespace pil {

class History {
 public:
  History(int num_gestures, int num_actions, int num_hand_states);

  // records that gesture g_next followed the executed step (s, a_next)
  void record(const State& s, int a_next, int g_next);

  // how often g followed (s, a_next)
  std::int64_t count(const State& s, int a_next, int g) const { return n_[index(s, a_next, g)]; }
  // total entries for (s, a_next); zero means prediction and correction are inactive there
  std::int64_t total(const State& s, int a_next) const;
  // P(g | s, a_next) for every gesture; empty when there is no matching entry
  std::vector<double> gesture_probabilities(const State& s, int a_next) const;
  // number of recorded steps
  std::int64_t size() const { return size_; }

  void set_raw(const State& s, int a_next, int g, std::int64_t n);

 private:
  size_t index(const State& s, int a, int g) const {
    return (((static_cast<size_t>(s.g) * na_ + s.a) * nh_ + s.h) * na_ + a) * ng_ + g;
  }
  int ng_, na_, nh_;
  std::vector<std::int64_t> n_;
  std::int64_t size_ = 0;
};

}  // namespace pil
