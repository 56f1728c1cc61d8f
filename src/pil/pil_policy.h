// The PIL framework (section 3) and its ablations: pil2 (modules 1, 2 and 3), pil1 (no
// anticipation), reactive (module 1 only) and the oracle (pil2 that knows the meanings).
#pragma once

#include <optional>
#include <string>

#include "pil/association_table.h"
#include "pil/history.h"
#include "pil/policy.h"

namespace pil {

class PilPolicy final : public Policy {
 public:
  struct Options {
    bool anticipation = true;  // module 2 for unknown states
    bool prediction = true;    // module 3: predict the next gesture
    bool correction = true;    // module 3: correct gestures that make the state invalid
  };

  PilPolicy(std::string name, const Vocabulary& vocab, Chooser& chooser, Options options);

  // prior knowledge of what each gesture means (the oracle): T(g, a, h, m) += 1 for every
  // meaning m of g, in every (a, h), counted as accepted
  void add_meanings(const std::vector<std::vector<int>>& meanings);

  const std::string& name() const override { return name_; }
  bool proactive() const override { return options_.prediction; }

  void begin_state(const State& s) override;
  Proposal propose(const State& s, ActionMask candidates) override;
  void feedback(const State& s, int a, bool ok) override;
  void executed(const State& s, int a) override;
  bool knows(const State& s) const override { return table_.known(s); }
  std::optional<int> predict_next_gesture(const State& s, int a) override;
  Correction correct_gesture(int g, const State& s_prev, int a_t, int h_t, ActionMask allowed,
                             bool have_prev) override;

  // the state is invalid when none of the actions the gesture is associated with can be
  // done now (section 3.3, "invalid state")
  bool invalid(const State& s, ActionMask allowed) const;

  Knowledge knowledge() const override;
  void load(const Knowledge& k) override;

  const AssociationTable& table() const { return table_; }
  const History& history() const { return history_; }

 private:
  std::string name_;
  Vocabulary vocab_;
  Chooser& chooser_;
  Options options_;
  AssociationTable table_;
  History history_;
  // the executed step (s_t, a_{t+1}) whose following gesture is not yet known
  std::optional<std::pair<State, int>> pending_;
};

// shared by the policies: checks a Knowledge against the vocabulary
void check_knowledge_fits(const Knowledge& k, const Vocabulary& vocab);

}  // namespace pil
