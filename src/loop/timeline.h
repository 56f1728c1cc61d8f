// One timeline of an episode (issue 19): every event of the protocol (a gaze, a gesture
// shown, its detection, the feedback as the robot read it, an action, the outcome of a trace
// row) with the trace row it belongs to, the simulated time at which it started and ended,
// and the image files that were written during it. Written as timeline.jsonl; the times are
// those of trace.tsv's start_s and end_s columns (the same clock).
//
// The clock is the episode's simulated time: interaction effort (detections) + neglect
// tolerance (gazes, motions, hand) + the windows waited through, without the wall-clock part
// of the physical world's planning (ActionOutcome::wall_s), so that the same scenario and
// seed give the same bytes on every machine.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace loop {

struct TimelineEvent {
  int row = 0;           // the trace row under way (rows settled so far + 1); 0 at the start
  double start_s = 0.0;  // simulated time
  double end_s = 0.0;
  std::string event;     // start, gaze, gesture, detection, feedback, action, outcome, end
  // what happened, as (field, JSON value) pairs in the order written
  std::vector<std::pair<std::string, std::string>> fields;
  std::vector<std::string> images;  // files written during the event (names in the dump folder)
};

class Timeline {
 public:
  TimelineEvent& add(int row, double start_s, double end_s, std::string event);
  // images written during a call whose event is added afterwards (a detection, an action)
  // wait for it; others go to the last event
  void begin_call() { in_call_ = true; }
  void end_call() { in_call_ = false; }
  void images(const std::vector<std::string>& files);
  const std::vector<TimelineEvent>& events() const { return events_; }

 private:
  std::vector<TimelineEvent> events_;
  std::vector<std::string> pending_;
  bool in_call_ = false;
};

// JSON values for TimelineEvent::fields
std::string json_string(const std::string& s);
std::string json_number(double x);  // fixed, 6 decimals (replays byte for byte)
std::string json_bool(bool b);

// one JSON object per line: {"row", "start_s", "end_s", "event", fields..., "images"}
void write_timeline_jsonl(std::ostream& out, const std::vector<TimelineEvent>& events);

}  // namespace loop
