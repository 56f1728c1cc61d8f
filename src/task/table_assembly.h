// The table-assembly task (section 2): N tables of four legs, legs on a stack within the
// robot's reach, the robot's hand, and the user's table top. It knows where the hand is,
// what it holds, which leg or location was pointed at, which actions are redundant, and
// applies an action's effect. Worlds use it as their book of the task; it moves nothing.
#pragma once

#include <string>
#include <vector>

#include "pil/vocabulary.h"
#include "task/task_vocabulary.h"

namespace task {

// what a pointing gesture indicates: a leg on the stack or a location in the workspace
struct Target {
  enum class Kind { none, object, location };
  Kind kind = Kind::none;
  int id = -1;
  bool operator==(const Target&) const = default;
};

enum class Place { home, object, human, location };
enum class LegState { stack, held, delivered, lost };

struct TaskLayout {
  int tables = 3;
  int legs_per_table = 4;
  int locations = 2;  // places in the workspace where the robot may put a leg down
};

// what executing an action did, for the trace and the user
struct Effect {
  bool grasped = false;    // a leg was taken from the stack
  bool delivered = false;  // a leg reached the user (into the palm or picked up)
  bool returned = false;   // a held leg was put back on the stack
  bool dropped = false;    // a leg let go at the user or a location was not taken: it fell
  int leg = -1;            // the leg concerned
  std::string note;        // readable: "grasped leg 3", "delivered leg 3 to palm"
};

// what became of the leg the hand let go, as a physical world saw it happen; by_the_book:
// the task's own rule (delivered at the user or a location, back on the stack elsewhere)
struct Release {
  enum class Kind { by_the_book, delivered, on_table, lost };
  Kind kind = Kind::by_the_book;
  std::string note;  // how, for the trace ("fell onto the table at (0.84, 0.47)")
};

class TableAssembly {
 public:
  TableAssembly(TaskVocabulary vocab, TaskLayout layout);

  const TaskVocabulary& vocabulary() const { return vocab_; }
  const TaskLayout& layout() const { return layout_; }

  // the pil hand state: occupied while a leg is held
  int hand_state() const;
  bool hand_closed() const { return closed_; }
  int held_leg() const { return held_; }
  Place place() const { return place_; }
  int place_id() const { return place_id_; }
  LegState leg(int i) const { return legs_.at(i); }
  int legs_total() const { return static_cast<int>(legs_.size()); }
  int legs_delivered() const { return delivered_; }
  int tables_done() const { return delivered_ / layout_.legs_per_table; }
  int legs_lost() const { return lost_; }
  // over when every leg is delivered or lost
  bool done() const { return delivered_ + lost_ == legs_total(); }

  // the first leg on the stack, or -1
  int next_stack_leg() const;
  // where "object" goes: the pointed leg if it is still on the stack, else the next one
  int object_target() const;
  // where "location" goes: the pointed location, else location 0
  int location_target() const;

  // a pointing gesture was seen with this target
  void point_at(const Target& t);

  // true when the action's effect already holds (pil-spec.md): the hand is already open or
  // closed as asked and the arm already where it would go
  // (a merged action: when either of its parts is, pil-spec.md)
  bool redundant(int action) const;
  // the actions that are not redundant now; where that leaves none (a merged vocabulary
  // with a closed, empty hand), those whose whole effect does not yet hold
  pil::ActionMask allowed() const;

  // applies the action's effect at once; a leg the hand lets go meets `release`: delivered,
  // or not taken (a failed handover or placement: on the table within reach, a leg again,
  // or lost)
  Effect apply(int action, const Release& release = {});

  // world faults (a physical world reports them): the held leg slipped out of the hand and
  // lies within reach again (back on the stack), or a leg is lost (on the floor, out of reach)
  void slipped(int leg);
  void lose(int leg);
  // the hand is no longer where the book had it (a grasp that missed pushed the leg away):
  // the arm counts as at home, so that reaching for the leg means something again
  void lose_place();

  // a readable one-line description ("hand open at leg 2, holding nothing, 3/12 delivered")
  std::string describe() const;

 private:
  bool at(Move m) const;
  bool hand_done(HandOp h) const;  // the hand part of an action already holds
  TaskVocabulary vocab_;
  TaskLayout layout_;
  std::vector<LegState> legs_;
  Place place_ = Place::home;
  int place_id_ = -1;
  bool closed_ = false;
  int held_ = -1;
  int delivered_ = 0;
  int lost_ = 0;
  int pointed_object_ = -1;
  int pointed_location_ = -1;
};

}  // namespace task
