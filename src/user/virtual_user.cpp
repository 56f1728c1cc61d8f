#include "user/virtual_user.h"

#include <stdexcept>
#include <string>

namespace user {

using task::HandOp;
using task::Move;

std::vector<std::vector<int>> paper_meanings(const task::TaskVocabulary& tv) {
  const auto& v = tv.vocab();
  std::vector<std::vector<int>> m(v.num_gestures());
  auto add = [&](const char* g, const char* a) {
    const int gi = v.find_gesture(g), ai = v.find_action(a);
    if (gi >= 0 && ai >= 0) m[gi].push_back(ai);
  };
  add("pointing", "object");
  add("pointing", "location");
  add("give_me", "human");
  add("grasp", "close");
  add("release", "open");
  return m;
}

void validate(const UserProfile& p, const task::TaskVocabulary& tv) {
  auto prob = [](double x, const char* field) {
    if (!(x >= 0.0 && x <= 1.0))
      throw std::invalid_argument(std::string(field) + ": expected a probability in [0, 1]");
  };
  prob(p.palm_prob, "palm_prob");
  prob(p.deviation_prob, "deviation_prob");
  prob(p.thumb_up_when_right, "thumb_up_when_right");
  prob(p.thumb_down_when_wrong, "thumb_down_when_wrong");
  prob(p.trust, "trust");
  prob(p.gesture_when_wrong, "gesture_when_wrong");
  prob(p.early_gesture_prob, "early_gesture_prob");
  prob(p.unseen_prob, "unseen_prob");
  prob(p.busy_prob, "busy_prob");
  if (p.busy_after_delivery < 0) throw std::invalid_argument("busy_after_delivery: expected >= 0");
  if (!(p.busy_s >= 0.0)) throw std::invalid_argument("busy_s: expected >= 0");
  const auto& v = tv.vocab();
  if (static_cast<int>(p.meanings.size()) != v.num_gestures())
    throw std::invalid_argument("meanings: expected an entry per gesture");
  std::vector<int> owner(v.num_actions(), -1);
  for (int g = 0; g < v.num_gestures(); ++g)
    for (int a : p.meanings[g]) {
      if (a < 0 || a >= v.num_actions())
        throw std::invalid_argument("meanings: unknown action for '" + v.gesture(g) + "'");
      if (owner[a] >= 0)
        throw std::invalid_argument("meanings: action '" + v.action(a) + "' is meant by both '" +
                                    v.gesture(owner[a]) + "' and '" + v.gesture(g) + "'");
      owner[a] = g;
    }
  // the user must be able to ask for every step of a delivery
  for (int a = 0; a < v.num_actions(); ++a) {
    const auto& e = tv.effect(a);
    const bool needed = e.move != Move::none || e.hand != HandOp::none;
    if (needed && owner[a] < 0)
      throw std::invalid_argument("meanings: no gesture means action '" + v.action(a) + "'");
  }
}

VirtualUser::VirtualUser(const task::TaskVocabulary& vocab, UserProfile profile, pil::Rng rng)
    : vocab_(vocab), profile_(std::move(profile)), rng_(rng) {
  if (profile_.meanings.empty()) profile_.meanings = paper_meanings(vocab_);
  validate(profile_, vocab_);
  gesture_of_action_.assign(vocab_.vocab().num_actions(), -1);
  for (int g = 0; g < static_cast<int>(profile_.meanings.size()); ++g)
    for (int a : profile_.meanings[g]) gesture_of_action_[a] = g;
}

Delivery VirtualUser::plan_for(int leg) {
  if (!profile_.plan.empty()) {
    if (!plans_.count(leg)) plans_[leg] = profile_.plan[leg % profile_.plan.size()];
    return plans_[leg];
  }
  // drawn once per leg, when the leg first matters
  auto it = plans_.find(leg);
  if (it == plans_.end())
    it = plans_
             .emplace(leg, rng_.bernoulli(profile_.palm_prob) ? Delivery::palm : Delivery::location)
             .first;
  return it->second;
}

int VirtualUser::choose_action(const task::TableAssembly& task) {
  // the primitive steps still needed for the current leg, in order
  struct Step {
    Move move;
    HandOp hand;
  };
  std::vector<Step> need;
  const int held = task.held_leg();
  if (held < 0) {
    if (task.hand_closed()) need.push_back({Move::none, HandOp::open});
    const bool at_leg = task.place() == task::Place::object && task.place_id() >= 0 &&
                        task.leg(task.place_id()) == task::LegState::stack;
    if (!at_leg || task.hand_closed()) need.push_back({Move::object, HandOp::none});
    need.push_back({Move::none, HandOp::close});
  } else {
    const Move dest = plan_for(held) == Delivery::palm ? Move::human : Move::location;
    const bool there = (dest == Move::human && task.place() == task::Place::human) ||
                       (dest == Move::location && task.place() == task::Place::location);
    if (!task.hand_closed()) need.push_back({Move::none, HandOp::close});
    if (!there) need.push_back({dest, HandOp::none});
    need.push_back({Move::none, HandOp::open});
  }

  // the action that does the longest prefix of those steps
  int best = -1, best_len = 0;
  for (int a = 0; a < vocab_.vocab().num_actions(); ++a) {
    const auto& e = vocab_.effect(a);
    int len = 0;
    size_t i = 0;
    if (e.move != Move::none) {
      if (need[i].move != e.move) continue;
      ++len;
      ++i;
      if (e.hand != HandOp::none) {
        if (i >= need.size() || need[i].hand != e.hand) continue;
        ++len;
      }
    } else {
      if (need[i].move != Move::none || need[i].hand != e.hand) continue;
      ++len;
    }
    if (len > best_len) best = a, best_len = len;
  }
  if (best < 0) {
    // no action of the vocabulary does the next step alone: take one that starts with it
    for (int a = 0; a < vocab_.vocab().num_actions() && best < 0; ++a) {
      const auto& e = vocab_.effect(a);
      if ((need[0].move != Move::none && e.move == need[0].move) ||
          (need[0].move == Move::none && e.hand == need[0].hand))
        best = a;
    }
  }
  return best;
}

Intent VirtualUser::intent(const task::TableAssembly& task) {
  Intent it;
  it.action = choose_action(task);
  if (it.action < 0) return it;
  it.sign.kind = task::Sign::Kind::instruction;
  it.sign.id = gesture_of_action_[it.action];
  // a gesture that asks for a motion to an object or a location points at it
  const Move m = vocab_.effect(it.action).move;
  if (m == Move::object) {
    it.sign.target = {task::Target::Kind::object, task.next_stack_leg()};
  } else if (m == Move::location) {
    const int leg = task.held_leg() >= 0 ? task.held_leg() : 0;
    it.sign.target = {task::Target::Kind::location, leg % task.layout().locations};
  }
  return it;
}

bool VirtualUser::busy_now() {
  if (busy_windows_ > 0) {
    --busy_windows_;
    return true;
  }
  return rng_.bernoulli(profile_.busy_prob);
}

bool VirtualUser::speaks_up(int action, Intent& intent, const task::TableAssembly& task) {
  if (action != intent.action) return rng_.bernoulli(profile_.gesture_when_wrong);

  // the deviation habit: change the current leg's delivery instead of going along
  const int held = task.held_leg();
  if (held >= 0 && !deviated_[held] && rng_.bernoulli(profile_.deviation_prob)) {
    deviated_[held] = true;
    plans_[held] = plan_for(held) == Delivery::palm ? Delivery::location : Delivery::palm;
    intent = this->intent(task);
    return true;
  }
  return !rng_.bernoulli(profile_.trust);
}

std::optional<task::Sign> VirtualUser::feedback_for(int action, const Intent& wanted) {
  task::Sign s;
  s.kind = task::Sign::Kind::feedback;
  if (action == wanted.action) {
    if (!rng_.bernoulli(profile_.thumb_up_when_right)) return std::nullopt;
    s.id = 0;
    return s;
  }
  if (!rng_.bernoulli(profile_.thumb_down_when_wrong)) return std::nullopt;
  s.id = 1;
  return s;
}

void VirtualUser::observe_failed(int action, const task::TableAssembly& task) {
  // (and the other way round: a palm the robot cannot reach)
  const int held = task.held_leg();
  if (held < 0) return;
  if (vocab_.effect(action).move == Move::location) plans_[held] = Delivery::palm;
  if (vocab_.effect(action).move == Move::human) plans_[held] = Delivery::location;
}

void VirtualUser::observe_executed(const task::Effect& effect) {
  if (effect.delivered) busy_windows_ += profile_.busy_after_delivery;
}

}  // namespace user
