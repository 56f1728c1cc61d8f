#include "task/table_assembly.h"

#include <stdexcept>

namespace task {

TableAssembly::TableAssembly(TaskVocabulary vocab, TaskLayout layout)
    : vocab_(std::move(vocab)), layout_(layout) {
  if (layout_.tables < 1) throw std::invalid_argument("tables: expected at least 1");
  if (layout_.legs_per_table < 1) throw std::invalid_argument("legs_per_table: expected >= 1");
  if (layout_.locations < 1) throw std::invalid_argument("locations: expected at least 1");
  legs_.assign(static_cast<size_t>(layout_.tables) * layout_.legs_per_table, LegState::stack);
}

int TableAssembly::hand_state() const {
  const auto& v = vocab_.vocab();
  return held_ >= 0 ? v.occupied() : v.free_hand();
}

int TableAssembly::next_stack_leg() const {
  for (int i = 0; i < legs_total(); ++i)
    if (legs_[i] == LegState::stack) return i;
  return -1;
}

int TableAssembly::object_target() const {
  if (pointed_object_ >= 0 && legs_[pointed_object_] == LegState::stack) return pointed_object_;
  return next_stack_leg();
}

int TableAssembly::location_target() const {
  return pointed_location_ >= 0 ? pointed_location_ : 0;
}

void TableAssembly::point_at(const Target& t) {
  if (t.kind == Target::Kind::object && t.id >= 0 && t.id < legs_total()) pointed_object_ = t.id;
  if (t.kind == Target::Kind::location && t.id >= 0 && t.id < layout_.locations)
    pointed_location_ = t.id;
}

bool TableAssembly::at(Move m) const {
  switch (m) {
    case Move::none:
      return true;
    case Move::object: {
      const int target = object_target();
      // nothing left to fetch: reaching for an object has no effect to bring about
      return target < 0 || (place_ == Place::object && place_id_ == target);
    }
    case Move::human:
      return place_ == Place::human;
    case Move::location:
      return place_ == Place::location && place_id_ == location_target();
  }
  return false;
}

bool TableAssembly::hand_done(HandOp h) const {
  return h == HandOp::none || (h == HandOp::open && !closed_) || (h == HandOp::close && closed_);
}

bool TableAssembly::redundant(int action) const {
  const ActionEffect& e = vocab_.effect(action);
  // a merged action (section 4.3: reach-and-close, deliver-and-open, place-and-open) is
  // offered only when each of its parts would be offered on its own (pil-spec.md)
  // (bringing a leg somewhere and opening there needs a leg in the hand)
  if (e.move != Move::none && e.hand != HandOp::none)
    return at(e.move) || hand_done(e.hand) || (e.hand == HandOp::open && held_ < 0);
  return at(e.move) && hand_done(e.hand);
}

pil::ActionMask TableAssembly::allowed() const {
  pil::ActionMask m;
  for (int a = 0; a < vocab_.vocab().num_actions(); ++a)
    if (!redundant(a)) m.set(a);
  if (!m.empty()) return m;
  // a state the merged actions cannot leave part by part (a grasp that slipped leaves a
  // closed, empty hand at the leg): offer what would change anything at all
  for (int a = 0; a < vocab_.vocab().num_actions(); ++a) {
    const ActionEffect& e = vocab_.effect(a);
    if (!(at(e.move) && hand_done(e.hand))) m.set(a);
  }
  return m;
}

Effect TableAssembly::apply(int action, const Release& release) {
  const ActionEffect& e = vocab_.effect(action);
  Effect out;

  // first the arm
  switch (e.move) {
    case Move::none:
      break;
    case Move::object: {
      const int target = object_target();
      if (target >= 0) {
        place_ = Place::object;
        place_id_ = target;
      }
      break;
    }
    case Move::human:
      place_ = Place::human;
      place_id_ = -1;
      break;
    case Move::location:
      place_ = Place::location;
      place_id_ = location_target();
      break;
  }

  // then the hand
  if (e.hand == HandOp::close && !closed_) {
    closed_ = true;
    if (held_ < 0 && place_ == Place::object && place_id_ >= 0 &&
        legs_[place_id_] == LegState::stack) {
      held_ = place_id_;
      legs_[held_] = LegState::held;
      out.grasped = true;
      out.leg = held_;
      out.note = "grasped leg " + std::to_string(held_);
    } else {
      out.note = "closed an empty hand";
    }
  } else if (e.hand == HandOp::open && closed_) {
    closed_ = false;
    if (held_ >= 0) {
      out.leg = held_;
      using K = Release::Kind;
      if (release.kind == K::on_table || release.kind == K::lost) {
        // let go at the user or a location and not taken: it fell
        out.dropped = true;
        if (release.kind == K::lost) {
          legs_[held_] = LegState::lost;
          ++lost_;
        } else {
          legs_[held_] = LegState::stack;
        }
        out.note = release.note.empty() ? "dropped leg " + std::to_string(held_) : release.note;
      } else if (release.kind == K::delivered || place_ == Place::human ||
                 place_ == Place::location) {
        // into the palm, or put down where the user picks it up and attaches it
        legs_[held_] = LegState::delivered;
        ++delivered_;
        out.delivered = true;
        out.note = std::string("delivered leg ") + std::to_string(held_) +
                   (place_ == Place::human ? " into the palm" : " to a location");
        if (!release.note.empty()) out.note += " (" + release.note + ")";
      } else {
        legs_[held_] = LegState::stack;
        out.returned = true;
        out.note = "put leg " + std::to_string(held_) + " back";
      }
      held_ = -1;
    } else {
      out.note = "opened the hand";
    }
  }
  if (out.note.empty()) out.note = std::string("moved to ") + move_name(e.move);
  return out;
}

void TableAssembly::slipped(int leg) {
  if (leg != held_) return;
  legs_[leg] = LegState::stack;
  held_ = -1;
}

void TableAssembly::lose_place() {
  place_ = Place::home;
  place_id_ = -1;
}

void TableAssembly::lose(int leg) {
  if (legs_.at(leg) == LegState::lost || legs_[leg] == LegState::delivered) return;
  if (leg == held_) held_ = -1;
  legs_[leg] = LegState::lost;
  ++lost_;
}

std::string TableAssembly::describe() const {
  static const char* kPlace[] = {"home", "leg", "user", "location"};
  std::string s = std::string("hand ") + (closed_ ? "closed" : "open") + " at " +
                  kPlace[static_cast<int>(place_)];
  if (place_id_ >= 0) s += " " + std::to_string(place_id_);
  s += held_ >= 0 ? ", holding leg " + std::to_string(held_) : ", holding nothing";
  s += ", " + std::to_string(delivered_) + "/" + std::to_string(legs_total()) + " delivered";
  return s;
}

}  // namespace task
