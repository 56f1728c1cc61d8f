// The interactive reinforcement learning baselines of section 4.1: IRL1 (Suay and Chernova,
// alpha 0.3, gamma 0.75) and IRL2 (Najar et al., alpha 0.3, gamma 0), each also at alpha 0.9.
// Tabular Q-learning over the PIL state, reward +1 for ok and -1 for not ok; reactive: no
// prediction, no correction, no anticipation.
#pragma once

#include <optional>
#include <string>
#include <tuple>

#include "pil/policy.h"

namespace pil {

class QLearningPolicy final : public Policy {
 public:
  QLearningPolicy(std::string name, const Vocabulary& vocab, Chooser& chooser, double alpha,
                  double gamma);

  const std::string& name() const override { return name_; }
  void begin_state(const State& s) override;
  Proposal propose(const State& s, ActionMask candidates) override;
  void feedback(const State& s, int a, bool ok) override;
  void executed(const State&, int) override {}
  void end_episode() override;
  bool knows(const State& s) const override;

  double q(const State& s, int a) const { return q_[index(s, a)]; }
  double alpha() const { return alpha_; }
  double gamma() const { return gamma_; }

  Knowledge knowledge() const override;
  void load(const Knowledge& k) override;

 private:
  size_t index(const State& s, int a) const {
    return ((static_cast<size_t>(s.g) * na_ + s.a) * nh_ + s.h) * na_ + a;
  }
  double max_q(const State& s) const;
  // Q(s,a) += alpha (r + gamma max_a' Q(s',a') - Q(s,a))
  void update(const State& s, int a, double r, double next_max);

  std::string name_;
  Vocabulary vocab_;
  Chooser& chooser_;
  double alpha_, gamma_;
  int ng_, na_, nh_;
  std::vector<double> q_;
  std::vector<bool> accepted_;  // some action was accepted in the state
  // an accepted step waits for its successor state to bootstrap from
  std::optional<std::pair<State, int>> pending_;
};

}  // namespace pil
