#include "pil/pil_policy.h"

#include <algorithm>
#include <stdexcept>

#include "pil/anticipation.h"

namespace pil {

PilPolicy::PilPolicy(std::string name, const Vocabulary& vocab, Chooser& chooser, Options options)
    : name_(std::move(name)),
      vocab_(vocab),
      chooser_(chooser),
      options_(options),
      table_(vocab.num_gestures(), vocab.num_actions(), vocab.num_hand_states()),
      history_(vocab.num_gestures(), vocab.num_actions(), vocab.num_hand_states()) {}

void PilPolicy::add_meanings(const std::vector<std::vector<int>>& meanings) {
  for (int g = 0; g < static_cast<int>(meanings.size()) && g < vocab_.num_gestures(); ++g)
    for (int m : meanings[g])
      for (int a = 0; a < vocab_.num_actions(); ++a)
        for (int h = 0; h < vocab_.num_hand_states(); ++h) table_.add_prior({g, a, h}, m, 1);
}

void PilPolicy::begin_state(const State& s) {
  // the gesture in force now is the one that followed the last executed step
  if (pending_) history_.record(pending_->first, pending_->second, s.g);
  pending_.reset();
}

Proposal PilPolicy::propose(const State& s, ActionMask candidates) {
  Proposal p;
  if (options_.anticipation && !table_.known(s)) {
    // module 2: rank by the anticipation score q (equation 7)
    p.module = Module::anticipation;
    p.scores = anticipate(table_, s);
  } else {
    // module 1: argmax P(a | s) (equations 1 and 2)
    p.module = table_.known(s) ? Module::association : Module::exploration;
    p.scores = table_.probabilities(s);
  }
  const std::vector<int> best = argmax_set(p.scores, [&](int a) { return candidates.has(a); });
  if (best.empty()) throw std::logic_error("PilPolicy::propose: no candidate");
  p.action = best.size() == 1 ? best[0] : chooser_.pick(best, ChoiceKind::action);
  return p;
}

void PilPolicy::feedback(const State& s, int a, bool ok) {
  if (ok)
    table_.reinforce(s, a);  // equation 3
  else
    table_.complement_feedback(s, a);  // equation 4
}

void PilPolicy::executed(const State& s, int a) { pending_ = {s, a}; }

std::optional<int> PilPolicy::predict_next_gesture(const State& s, int a) {
  if (!options_.prediction) return std::nullopt;
  // P(g_{t+1} | s_t, a_{t+1}) from the history; inactive without a matching entry
  const std::vector<double> p = history_.gesture_probabilities(s, a);
  if (p.empty()) return std::nullopt;
  const std::vector<int> best = argmax_set(p, [](int) { return true; });
  return best.size() == 1 ? best[0] : chooser_.pick(best, ChoiceKind::prediction);
}

bool PilPolicy::invalid(const State& s, ActionMask allowed) const {
  const int na = vocab_.num_actions();
  // the actions the gesture is associated with: those accepted in s itself when s is
  // known, otherwise those accepted after g in any state
  std::vector<std::int64_t> ok(na, 0);
  if (table_.known(s)) {
    for (int x = 0; x < na; ++x) ok[x] = table_.ok_count(s, x);
  } else {
    for (int a = 0; a < na; ++a)
      for (int h = 0; h < vocab_.num_hand_states(); ++h)
        for (int x = 0; x < na; ++x) ok[x] += table_.raw_ok(s.g, a, h, x);
  }
  const std::int64_t top = *std::max_element(ok.begin(), ok.end());
  if (top == 0) return false;  // nothing learnt about g: no reason to doubt it
  // an association counts when it holds at least half as often as the strongest one, so a
  // stray ok under a noisy detector does not make every gesture look valid
  for (int x = 0; x < na; ++x)
    if (ok[x] * 2 >= top && allowed.has(x)) return false;
  return true;
}

Correction PilPolicy::correct_gesture(int g, const State& s_prev, int a_t, int h_t,
                                      ActionMask allowed, bool have_prev) {
  Correction c{g, false, false};
  if (!options_.correction) return c;
  if (!invalid({g, a_t, h_t}, allowed)) return c;
  c.invalid = true;
  if (!have_prev) return c;
  // P(g_t | s_{t-1}, a_t) from the history; the most likely gesture that makes a valid state
  const std::vector<double> p = history_.gesture_probabilities(s_prev, a_t);
  if (p.empty()) return c;
  const std::vector<int> best = argmax_set(p, [&](int x) {
    return x != g && p[x] > 0.0 && !invalid({x, a_t, h_t}, allowed);
  });
  if (best.empty()) return c;
  c.gesture = best.size() == 1 ? best[0] : chooser_.pick(best, ChoiceKind::correction);
  c.corrected = true;
  return c;
}

void check_knowledge_fits(const Knowledge& k, const Vocabulary& vocab) {
  if (k.gestures != vocab.gestures() || k.actions != vocab.actions() ||
      k.hand_states != vocab.hand_states())
    throw std::invalid_argument(
        "learnt associations use another vocabulary (gestures, actions or hand states differ)");
  auto in = [](int v, int n) { return v >= 0 && v < n; };
  const int ng = vocab.num_gestures(), na = vocab.num_actions(), nh = vocab.num_hand_states();
  for (const auto& c : k.table)
    if (!in(c.g, ng) || !in(c.a, na) || !in(c.h, nh) || !in(c.a_next, na))
      throw std::invalid_argument("learnt associations: a table cell is out of range");
  for (const auto& c : k.history)
    if (!in(c.g, ng) || !in(c.a, na) || !in(c.h, nh) || !in(c.a_next, na) || !in(c.g_next, ng))
      throw std::invalid_argument("learnt associations: a history cell is out of range");
  for (const auto& c : k.q)
    if (!in(c.g, ng) || !in(c.a, na) || !in(c.h, nh) || !in(c.a_next, na))
      throw std::invalid_argument("learnt associations: a Q cell is out of range");
}

Knowledge PilPolicy::knowledge() const {
  Knowledge k;
  k.method = name_;
  k.gestures = vocab_.gestures();
  k.actions = vocab_.actions();
  k.hand_states = vocab_.hand_states();
  const int ng = vocab_.num_gestures(), na = vocab_.num_actions(), nh = vocab_.num_hand_states();
  for (int g = 0; g < ng; ++g)
    for (int a = 0; a < na; ++a)
      for (int h = 0; h < nh; ++h)
        for (int x = 0; x < na; ++x) {
          if (const auto n = table_.raw_count(g, a, h, x))
            k.table.push_back({g, a, h, x, n, table_.raw_ok(g, a, h, x)});
          for (int y = 0; y < ng; ++y)
            if (const auto m = history_.count({g, a, h}, x, y))
              k.history.push_back({g, a, h, x, y, m});
        }
  return k;
}

void PilPolicy::load(const Knowledge& k) {
  check_knowledge_fits(k, vocab_);
  if (k.table.empty() && !k.q.empty())
    throw std::invalid_argument("learnt associations hold Q values of '" + k.method +
                                "', not the table T a PIL method learns from");
  for (const auto& c : k.table) table_.set_raw(c.g, c.a, c.h, c.a_next, c.count, c.ok);
  for (const auto& c : k.history) history_.set_raw({c.g, c.a, c.h}, c.a_next, c.g_next, c.n);
}

}  // namespace pil
