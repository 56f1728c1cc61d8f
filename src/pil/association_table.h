// Module 1 of section 3.1: the 4-D table T over (g, a, h, a_next) and the probabilities
// P(a | s) it gives (equation 2), updated by ok feedback (equation 3) and by complement
// feedback on not ok (equation 4). A second table counts real ok signals only, so that a
// state is "known" once some action was accepted in it (section 3.2, when to anticipate).
#pragma once

#include <cstdint>
#include <vector>

#include "pil/vocabulary.h"

namespace pil {

class AssociationTable {
 public:
  AssociationTable(int num_gestures, int num_actions, int num_hand_states);

  int num_gestures() const { return ng_; }
  int num_actions() const { return na_; }
  int num_hand_states() const { return nh_; }

  // T(s, a)
  std::int64_t count(const State& s, int a) const { return t_[index(s, a)]; }
  // number of ok signals given to (s, a)
  std::int64_t ok_count(const State& s, int a) const { return ok_[index(s, a)]; }
  // sum over a of T(s, a)
  std::int64_t row_sum(const State& s) const;
  // true once any action was accepted (ok) in s: the association of s is known
  bool known(const State& s) const;

  // P(a | s) for every action (equation 2); uniform where the row sums to zero
  std::vector<double> probabilities(const State& s) const;

  // ok for (s, a): T(s, a) += 1 (equation 3)
  void reinforce(const State& s, int a);
  // not ok for (s, a): T(s, x) += 1 for every x != a (equation 4, complement feedback)
  void complement_feedback(const State& s, int a);
  // prior knowledge: T(s, a) += w and counts as w ok signals (used by the oracle policy)
  void add_prior(const State& s, int a, std::int64_t w);

  // raw access for anticipation, saving and loading
  std::int64_t raw_count(int g, int a, int h, int a_next) const {
    return t_[index({g, a, h}, a_next)];
  }
  std::int64_t raw_ok(int g, int a, int h, int a_next) const {
    return ok_[index({g, a, h}, a_next)];
  }
  void set_raw(int g, int a, int h, int a_next, std::int64_t count, std::int64_t ok);

 private:
  size_t index(const State& s, int a) const {
    return ((static_cast<size_t>(s.g) * na_ + s.a) * nh_ + s.h) * na_ + a;
  }
  int ng_, na_, nh_;
  std::vector<std::int64_t> t_;
  std::vector<std::int64_t> ok_;
};

}  // namespace pil
