// One collaboration episode: the protocol of pil-spec.md between a virtual user, a
// perception, a PIL policy and a world, with the counters of section 4.1 and the time
// metrics of section 4.2. It knows the world and the perception only through task/'s seams.
#pragma once

#include <array>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "loop/timeline.h"
#include "pil/policy.h"
#include "task/perception.h"
#include "task/world.h"
#include "user/virtual_user.h"

namespace loop {

struct EpisodeConfig {
  int max_rows = 2000;             // announced candidates before the episode is cut off
  int max_repeats = 25;            // attempts at one gesture before the episode is cut off
  int max_world_failures = 3;      // actions in a row the world cannot carry out, then it ends
  double ready_window_s = 2.0;     // how long the robot waits for a gesture after its face gaze
  double feedback_window_s = 2.0;  // silence this long after a gaze counts as ok
  // after each action gaze the robot looks back at the user's face for the feedback window
  // (section 5's suggestion); the camera perception needs it to see the thumb
  bool face_for_feedback = false;
};

// where the gesture g_t of a state came from
enum class Source { shown, predicted, corrected };
const char* source_name(Source s);

// what the perception made of one shown sign: a discard, or a sign with its confidence
struct DetectedSign {
  bool discarded = false;
  bool unseen = false;  // shown outside the camera's view or too briefly: nothing detected
  task::Sign::Kind kind = task::Sign::Kind::instruction;
  int id = -1;
  double confidence = 0.0;
  bool operator==(const DetectedSign&) const = default;
};

// one announced candidate: a row of the paper's table 1, plus what chose it
struct TraceRow {
  int t = 0;
  pil::State s;
  int gaze = -1;                 // e_{t+1}
  bool ok = false;               // f_{t+1}
  int action = -1;               // a_{t+1}
  std::optional<int> predicted;  // g_{t+1}, after an executed action
  pil::Module module = pil::Module::association;
  Source source = Source::shown;
  bool went_on = false;     // the step went on from module 3's prediction (predictions_used)
  int meant_gesture = -1;   // the gesture the user meant (differs when misdetected)
  int shown_feedback = -1;  // -1 silence, 0 thumb_up, 1 thumb_down (as shown)
  std::string note;         // the action's effect, when executed
  // what the perception made of each sign shown for this row, attempt by attempt (the
  // instruction gesture, then the feedback); trace.h writes them as "pointing@0.93"
  std::vector<DetectedSign> detected;
  // the simulated time (timeline.h's clock) at which the row began (when the previous row
  // was settled; 0 for the first) and at which it was settled
  double start_s = 0.0, end_s = 0.0;
};

struct Counters {
  int instruction_gestures = 0;  // shown, repeats included
  int feedback_gestures = 0;     // thumb_up and thumb_down shown, repeats included
  int manipulations = 0;         // executed actions
  int action_gazes = 0;          // gazes that announce an action
  int face_gazes = 0;            // gazes at the user's face (E's "face", section 2.2)
  int discarded = 0;             // low-confidence detections the user repeated
  int unseen_gestures = 0;       // shown out of view or too briefly, repeated (section 4.3)
  int early_gestures = 0;        // shown while the robot was busy, not acted on (section 4.3)
  int misdetections = 0;         // gestures detected as another one
  int detected_correctly = 0;    // signs detected as the one shown (repeats included)
  int predictions_used = 0;      // steps that went on from a predicted gesture
  int predictions_rejected = 0;  // of those, rejected by the user
  int corrections = 0;           // invalid gestures corrected (section 3.3)
  int invalid_uncorrected = 0;   // invalid gestures the robot could not correct
  int world_failures = 0;        // actions the world could not carry out
  double ie_s = 0.0;             // interaction effort: time detecting gestures
  double nt_s = 0.0;             // neglect tolerance: planning, motion, hand, gaze
  double wait_s = 0.0;           // windows waited through (neither IE nor NT)
  int legs_total = 0;
  int legs_delivered = 0;
  int legs_lost = 0;  // on the floor or out of reach (a physical world's fault)
  // per sign class, repeats included: {shown, detected as shown}; instruction gestures by id,
  // feedback 0 thumb_up and 1 thumb_down
  std::vector<std::array<int, 2>> instruction_signs;
  std::array<std::array<int, 2>, 2> feedback_signs{};

  int gestures() const { return instruction_gestures + feedback_gestures; }
  // the share of shown signs detected as shown: the measured detection rate d
  double detection_rate_measured() const {
    return gestures() > 0 ? static_cast<double>(detected_correctly) / gestures() : 0.0;
  }
  // section 4.1: "the sum of the number of manipulation actions from A and the number of
  // gaze movements from E", where E includes face (section 2.2)
  int robot_actions() const { return manipulations + action_gazes + face_gazes; }
  double rad() const { return ie_s + nt_s > 0.0 ? ie_s / (ie_s + nt_s) : 0.0; }  // eq. 8
};

struct EpisodeResult {
  Counters counters;
  std::vector<TraceRow> trace;
  bool completed = false;   // every leg delivered
  std::string stop_reason;  // why it ended early, when it did
};

// A person in the loop (pilsim view): asked at each ready window and each feedback window,
// before the virtual user's choice is used, so that a person can show the gestures instead.
struct PersonChoice {
  enum class Kind { pass, silence, sign };  // pass: the virtual user's choice stands
  Kind kind = Kind::pass;
  task::Sign sign;
};
class Person {
 public:
  virtual ~Person() = default;
  // a ready window: the virtual user would show want.sign, or stay silent when `silent`;
  // asked again with `robot_waits` when the user stayed silent and the robot cannot go on
  // by itself (then silence or pass lets the virtual user show its gesture)
  virtual PersonChoice instruction(const user::Intent& want, bool silent, bool robot_waits) = 0;
  // the gaze announces `action`; the virtual user would show `would` (nullopt: silence)
  virtual PersonChoice feedback(int action, const std::optional<task::Sign>& would) = 0;
};

class Episode {
 public:
  Episode(const task::TaskVocabulary& vocab, task::World& world, task::Perception& perception,
          user::VirtualUser& user, pil::Policy& policy, EpisodeConfig config);
  EpisodeResult run();

  // called with the step (1 + the trace row's index) and the phase: "gaze" once the gaze
  // announcing the row's candidate is held, "end" once the row is settled (executed,
  // rejected or failed); step 0 "start" before the first gesture. For image dumps.
  using Observer = std::function<void(int step, const std::string& phase)>;
  void set_observer(Observer o) { observer_ = std::move(o); }
  // a person in the loop, or nullptr (the virtual user alone); not owned
  void set_person(Person* p) { person_ = p; }
  // the trace and the counters so far (for an observer while run() is under way)
  const EpisodeResult& progress() const { return result_; }
  // records every event into `timeline` (timeline.h), or nothing with nullptr; not owned
  void set_timeline(Timeline* timeline) { timeline_ = timeline; }
  // image files just written (by an observer, or during a detection or an action): listed
  // with their event of the timeline
  void images_written(const std::vector<std::string>& files) {
    if (timeline_) timeline_->images(files);
  }
  // the episode's simulated time so far (timeline.h)
  double now() const {
    const Counters& c = result_.counters;
    return c.ie_s + c.nt_s + c.wait_s - wall_s_;
  }

 private:
  // the user shows a sign until it is detected (discarded and unseen ones are repeated)
  std::optional<task::Detection> show(const task::Sign& sign);
  std::vector<DetectedSign> detected_;  // show()'s attempts since the last row began
  void face_gaze();
  void record(TraceRow& row);
  // a timeline event of the row under way (nullptr without a timeline)
  TimelineEvent* event(double start_s, const char* what);
  void gaze_event(double start_s, int gaze, int announces);
  // a detected instruction gesture, checked by module 3's correction (section 3.3)
  struct Admitted {
    bool stands = true;  // false: invalid and not corrected; the robot waits
    int gesture = -1;    // the gesture in force (the corrected one, when corrected)
    Source source = Source::shown;
  };
  Admitted admit(const task::Detection& det, int& doubted);
  // after an execution: does the robot go on from its prediction, without a face gaze?
  bool goes_on() const;

  // the step that led here: s_{t-1}, a_t, h_t, and g_{t+1} predicted after it
  std::optional<pil::State> s_prev_;
  int a_t_ = 0;
  int h_t_ = 0;
  std::optional<int> prediction_;

  const task::TaskVocabulary& vocab_;
  task::World& world_;
  task::Perception& perception_;
  user::VirtualUser& user_;
  pil::Policy& policy_;
  EpisodeConfig config_;
  EpisodeResult result_;
  Observer observer_;
  Person* person_ = nullptr;
  Timeline* timeline_ = nullptr;
  double wall_s_ = 0.0;     // the wall-clock part of NT (ActionOutcome::wall_s), off the clock
  double row_start_ = 0.0;  // when the row under way began
};

}  // namespace loop
