#include "pil/association_table.h"

#include <stdexcept>

namespace pil {

AssociationTable::AssociationTable(int num_gestures, int num_actions, int num_hand_states)
    : ng_(num_gestures), na_(num_actions), nh_(num_hand_states) {
  if (ng_ <= 0 || na_ <= 0 || nh_ <= 0)
    throw std::invalid_argument("AssociationTable: every dimension must be positive");
  const size_t n = static_cast<size_t>(ng_) * na_ * nh_ * na_;
  t_.assign(n, 0);
  ok_.assign(n, 0);
}

std::int64_t AssociationTable::row_sum(const State& s) const {
  std::int64_t sum = 0;
  for (int a = 0; a < na_; ++a) sum += count(s, a);
  return sum;
}

bool AssociationTable::known(const State& s) const {
  for (int a = 0; a < na_; ++a)
    if (ok_count(s, a) > 0) return true;
  return false;
}

std::vector<double> AssociationTable::probabilities(const State& s) const {
  // equation 2: frequencies over the row; no observations -> uniform
  std::vector<double> p(na_, 1.0 / na_);
  const std::int64_t sum = row_sum(s);
  if (sum == 0) return p;
  for (int a = 0; a < na_; ++a) p[a] = static_cast<double>(count(s, a)) / static_cast<double>(sum);
  return p;
}

void AssociationTable::reinforce(const State& s, int a) {
  // equation 3
  t_[index(s, a)] += 1;
  ok_[index(s, a)] += 1;
}

void AssociationTable::complement_feedback(const State& s, int a) {
  // equation 4: every other action of the state gains one
  for (int x = 0; x < na_; ++x)
    if (x != a) t_[index(s, x)] += 1;
}

void AssociationTable::add_prior(const State& s, int a, std::int64_t w) {
  t_[index(s, a)] += w;
  ok_[index(s, a)] += w;
}

void AssociationTable::set_raw(int g, int a, int h, int a_next, std::int64_t count,
                               std::int64_t ok) {
  if (count < 0 || ok < 0 || ok > count)
    throw std::invalid_argument("AssociationTable: counts must satisfy 0 <= ok <= count");
  t_[index({g, a, h}, a_next)] = count;
  ok_[index({g, a, h}, a_next)] = ok;
}

}  // namespace pil
