#include "pil/q_learning_policy.h"

#include <algorithm>
#include <stdexcept>

#include "pil/pil_policy.h"

namespace pil {

QLearningPolicy::QLearningPolicy(std::string name, const Vocabulary& vocab, Chooser& chooser,
                                 double alpha, double gamma)
    : name_(std::move(name)),
      vocab_(vocab),
      chooser_(chooser),
      alpha_(alpha),
      gamma_(gamma),
      ng_(vocab.num_gestures()),
      na_(vocab.num_actions()),
      nh_(vocab.num_hand_states()) {
  if (!(alpha > 0.0 && alpha <= 1.0)) throw std::invalid_argument("irl: alpha must be in (0, 1]");
  if (!(gamma >= 0.0 && gamma < 1.0)) throw std::invalid_argument("irl: gamma must be in [0, 1)");
  q_.assign(static_cast<size_t>(ng_) * na_ * nh_ * na_, 0.0);
  accepted_.assign(static_cast<size_t>(ng_) * na_ * nh_, false);
}

double QLearningPolicy::max_q(const State& s) const {
  double m = q(s, 0);
  for (int a = 1; a < na_; ++a) m = std::max(m, q(s, a));
  return m;
}

void QLearningPolicy::update(const State& s, int a, double r, double next_max) {
  double& v = q_[index(s, a)];
  v += alpha_ * (r + gamma_ * next_max - v);
}

void QLearningPolicy::begin_state(const State& s) {
  // the accepted step's successor is now known: bootstrap from it
  if (pending_) update(pending_->first, pending_->second, 1.0, max_q(s));
  pending_.reset();
}

Proposal QLearningPolicy::propose(const State& s, ActionMask candidates) {
  Proposal p;
  p.module = Module::q_learning;
  p.scores.resize(na_);
  for (int a = 0; a < na_; ++a) p.scores[a] = q(s, a);
  const std::vector<int> best = argmax_set(p.scores, [&](int a) { return candidates.has(a); });
  if (best.empty()) throw std::logic_error("QLearningPolicy::propose: no candidate");
  p.action = best.size() == 1 ? best[0] : chooser_.pick(best, ChoiceKind::action);
  return p;
}

void QLearningPolicy::feedback(const State& s, int a, bool ok) {
  if (ok) {
    // reward +1; the successor state comes with the next gesture
    accepted_[index(s, 0) / na_] = true;
    pending_ = {s, a};
  } else {
    // reward -1; the robot stays in s
    update(s, a, -1.0, max_q(s));
  }
}

void QLearningPolicy::end_episode() {
  if (pending_) update(pending_->first, pending_->second, 1.0, 0.0);
  pending_.reset();
}

bool QLearningPolicy::knows(const State& s) const { return accepted_[index(s, 0) / na_]; }

Knowledge QLearningPolicy::knowledge() const {
  Knowledge k;
  k.method = name_;
  k.gestures = vocab_.gestures();
  k.actions = vocab_.actions();
  k.hand_states = vocab_.hand_states();
  for (int g = 0; g < ng_; ++g)
    for (int a = 0; a < na_; ++a)
      for (int h = 0; h < nh_; ++h)
        for (int x = 0; x < na_; ++x)
          if (const double v = q({g, a, h}, x); v != 0.0) k.q.push_back({g, a, h, x, v});
  return k;
}

void QLearningPolicy::load(const Knowledge& k) {
  check_knowledge_fits(k, vocab_);
  if (k.q.empty() && !k.table.empty())
    throw std::invalid_argument("learnt associations hold the table T of '" + k.method +
                                "', not the Q values an IRL method learns from");
  for (const auto& c : k.q) {
    q_[index({c.g, c.a, c.h}, c.a_next)] = c.q;
    if (c.q > 0.0) accepted_[index({c.g, c.a, c.h}, 0) / na_] = true;
  }
}

}  // namespace pil
