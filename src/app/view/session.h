// One episode of a scenario's physical world, run on a worker thread so that a window (or
// the demo) can watch it: the worker pauses at every phase of the protocol (the start, each
// gaze held, each row settled) and waits to be let go, one pause at a time; at each pause it
// copies what the panels show (the scene as render bodies, the state s_t, the ranked
// candidates, T, the prediction, the counters, the gaze cue) under a mutex. A person in the
// loop (loop::Person) can show the gestures in place of the virtual user: keyed signs are
// queued and taken at the next window of their kind, or, when the person plays, the worker
// waits for them. The signs go through the scenario's perception: the oracle behind a posed
// hand, or the camera perception (the hand posed, the head camera rendered on the worker's own
// headless GL context, the shipped detector reading it). Deterministic for a scenario and
// seed when driven pause by pause.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/scenario.h"
#include "app/view/cue.h"
#include "loop/episode.h"
#include "pil/knowledge.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace app::view {

struct SessionOptions {
  std::string method;          // "" = the scenario's
  std::optional<std::uint64_t> seed;
  std::optional<double> detection_rate;
  int max_steps = 0;           // stop after this many trace rows (0: the whole episode)
  bool alternate_face = false;  // each action gaze followed by a face gaze (paper, section 5)
  bool person_plays = false;    // the worker waits for the person at every window
  std::string perception;       // "" = the scenario's; "oracle" or "camera"
};

// what the detector saw for the last sign shown (the camera perception only)
struct Seen {
  int views = 0;            // frames the detector has read so far (0: none yet)
  std::string shown;        // the gesture the hand showed
  std::string detected;     // what the detector read: a gesture, "discard" or "no hand"
  std::string best;         // the classifier's best class, even when discarded
  double confidence = 0;    // the best class's share of the votes for a gesture
  bool in_view = false;     // the whole hand was inside the image
  std::string taken;        // what the loop got from it: a sign ("pointing at leg 2") or "discard"
  cv::Mat rgb;              // the frame the detector saw (RGB order), the hand's box drawn
};

// one action as the candidates panel shows it
struct Candidate {
  int action = -1;
  double p = 0;      // P(a|s), equations 1-2
  double q = 0;      // the anticipation score q_a, equations 5-7
  double score = 0;  // what ranked the candidates (P, q or Q)
  bool candidate = false;  // allowed now: not redundant, not rejected
  bool rejected = false;   // rejected in this state
  bool chosen = false;     // the one announced
};

// what the panels show, copied at each pause
struct Panel {
  int pauses = 0;           // pictures published before this one (0: the constructor's)
  std::string phase;        // start, gaze, face, end, done
  int step = 0;             // trace rows so far
  double time_s = 0;        // the episode's simulated time (loop/timeline.h's clock)
  std::optional<pil::State> state;  // s_t in force (after the last begin_state or proposal)
  bool have_proposal = false;
  pil::Module module = pil::Module::association;
  std::vector<Candidate> candidates;  // ranked, best first
  std::vector<pil::Knowledge::TableCell> table;  // T's non-zero cells
  std::optional<int> prediction;      // the last predicted g_{t+1}
  loop::Counters counters;
  std::vector<loop::TraceRow> recent;  // the last rows of the trace
  Cue cue;                             // the gaze the head holds
  std::string hand;                    // the gesture the virtual hand shows ("" none)
  std::string task;                    // the task in words
  std::string waiting;                 // "" or "instruction" / "feedback": waits for the person
  std::string suggestion;              // what the virtual user would show there
  std::string perception;              // "oracle" or "camera"
  Seen seen;                           // the camera perception's last view
  bool finished = false;
  bool completed = false;
  std::string stop_reason, error;
};

// the scene at a pause, for drawing
struct Picture {
  std::vector<render::Body> bodies;  // the scene (no cue markers)
  render::Camera head;               // the head camera's pose (intrinsics as given)
};

class Session {
 public:
  // builds the scenario's physical world, the policy and the episode; throws InputError
  Session(const Scenario& sc, SessionOptions options);
  ~Session();  // stops the worker
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // starts the worker and waits for its first pause ("start"); rethrows what failed while the
  // worker set up the camera perception (render::RenderError without a headless GL context)
  void start();
  // lets the worker go on to its next pause (no-op unless it is at a pause)
  void release();
  // waits until the worker is at a pause, waits for the person or is finished
  void wait_idle();
  bool idle() const;
  bool at_pause() const;
  bool finished() const;

  // a person in the loop: the next instruction window shows `gesture` (an index of G;
  // pointing gets its target from the task), or stays silent; the next feedback window
  // shows thumb_up (0) or thumb_down (1), or stays silent; pass lets the virtual user choose
  void key_instruction(int gesture);
  void key_feedback(int f);
  void key_silence();  // for whichever window comes next (or is waited at)
  void key_pass();
  void set_person_plays(bool on);
  bool person_plays() const;
  std::string pending() const;  // the keyed signs not yet taken, in words

  Panel panel() const;
  Picture picture() const;
  const Scenario& scenario() const { return sc_; }
  const std::string& perception() const { return perception_; }  // "oracle" or "camera"
  const pil::Vocabulary& vocab() const { return sc_.vocab.vocab(); }
  // for tests: the episode's final result, once finished
  loop::EpisodeResult result() const;
  pil::Knowledge learnt() const;

  struct Impl;  // the worker's world, its decorators and the person

 private:
  void worker();
  // worker side: copy what the panels show, then wait to be let go
  void pause(const std::string& phase);
  void publish(const std::string& phase);
  loop::PersonChoice wait_person(const std::string& kind, const std::string& suggestion,
                                 bool robot_waits, const user::Intent* want);

  Scenario sc_;
  SessionOptions options_;
  std::string perception_;
  std::exception_ptr setup_error_;  // the worker's, read by start() once the worker is idle
  std::unique_ptr<Impl> impl_;
  std::thread thread_;

  mutable std::mutex m_;
  std::condition_variable cv_;
  enum class Run { not_started, running, at_pause, waiting, finished } run_ = Run::not_started;
  bool token_ = false, quit_ = false;
  bool plays_ = false;
  std::optional<loop::PersonChoice> pending_instruction_, pending_feedback_;
  std::optional<loop::PersonChoice::Kind> pending_any_;  // silence or pass, next window
  std::string waiting_;
  Panel panel_;
  int publishes_ = 0;
  Picture picture_;
  loop::EpisodeResult result_;
  pil::Knowledge learnt_;

  friend struct SessionAccess;
};

}  // namespace app::view
