// A policy decides, in state s_t, which candidate action a_{t+1} to announce, learns from
// the user's feedback, and (when proactive) predicts and corrects gestures. The loop owns
// the protocol (pil-spec.md); a policy only answers its questions.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pil/chooser.h"
#include "pil/knowledge.h"
#include "pil/vocabulary.h"

namespace pil {

// which module of the framework chose an action (a column of the trace)
enum class Module { association, exploration, anticipation, q_learning };
const char* module_name(Module m);

struct Proposal {
  int action = -1;
  Module module = Module::association;
  std::vector<double> scores;  // per action: P(a|s), q_a or Q(s, a), whichever ranked them
};

struct Correction {
  int gesture = -1;        // the gesture that stands
  bool corrected = false;  // true when module 3 replaced the detected gesture
  bool invalid = false;    // true when the detected gesture made the state invalid
};

class Policy {
 public:
  virtual ~Policy() = default;

  virtual const std::string& name() const = 0;
  // true for policies that predict the next gesture and correct invalid ones (section 3.3)
  virtual bool proactive() const { return false; }

  // a new state is in force; called once per state, before feedback on it
  virtual void begin_state(const State& s) = 0;
  // the next candidate for s among `candidates` (non-empty: not redundant, not rejected)
  virtual Proposal propose(const State& s, ActionMask candidates) = 0;
  // the user's feedback on candidate a in state s (ok: thumb_up or silence)
  virtual void feedback(const State& s, int a, bool ok) = 0;
  // a was executed in state s
  virtual void executed(const State& s, int a) = 0;
  // the episode is over
  virtual void end_episode() {}

  // true when some action has been accepted in s (its association is known)
  virtual bool knows(const State& s) const = 0;
  // module 3: the gesture most likely to follow the executed (s, a), if any is recorded
  virtual std::optional<int> predict_next_gesture(const State&, int) { return std::nullopt; }
  // module 3: check a detected gesture g_t against the state it makes, given the step
  // (s_{t-1}, a_t) that led here and the actions that are not redundant now
  virtual Correction correct_gesture(int g, const State& /*s_prev*/, int /*a_t*/, int /*h_t*/,
                                     ActionMask /*allowed*/, bool /*have_prev*/) {
    return {g, false, false};
  }

  virtual Knowledge knowledge() const = 0;
  // throws std::invalid_argument when the knowledge does not fit the vocabulary
  virtual void load(const Knowledge& k) = 0;
};

// The methods of section 4.1: "pil2", "pil1", "reactive", "oracle", "irl1", "irl2", where
// an IRL name may carry its learning rate as "irl1@0.9" (default alpha 0.3; gamma 0.75 for
// irl1, 0 for irl2). `meanings[g]` lists the actions gesture g means to the user: only the
// oracle uses it. Throws std::invalid_argument for an unknown method.
std::unique_ptr<Policy> make_policy(const std::string& method, const Vocabulary& vocab,
                                    Chooser& chooser,
                                    const std::vector<std::vector<int>>& meanings);

// true when `method` names a policy make_policy can build
bool is_known_method(const std::string& method);

// the methods of the paper's figure 4 plus the oracle, in plotting order
std::vector<std::string> paper_methods();

}  // namespace pil
