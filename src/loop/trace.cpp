#include "loop/trace.h"

#include <cstdio>

namespace loop {

std::string detected_label(const DetectedSign& d, const pil::Vocabulary& v) {
  char conf[16];
  std::snprintf(conf, sizeof conf, "@%.2f", d.confidence);
  if (d.unseen) return "unseen";
  if (d.discarded) return std::string("discard") + conf;
  if (d.kind == task::Sign::Kind::feedback)
    return std::string(d.id == 0 ? "thumb_up" : "thumb_down") + conf;
  return v.gesture(d.id) + conf;
}

void write_trace_tsv(std::ostream& out, const std::vector<TraceRow>& trace,
                     const pil::Vocabulary& v) {
  out << "t\tg_t\ta_t\th_t\te_next\tf_next\ta_next\tg_next\tmodule\tsource\tmeant\tfeedback"
         "\tdetected\tnote\tstart_s\tend_s\n";
  static const char* kFeedback[] = {"none", "thumb_up", "thumb_down"};
  for (const TraceRow& r : trace) {
    out << r.t << '\t' << v.gesture(r.s.g) << '\t' << v.action(r.s.a) << '\t' << v.hand_state(r.s.h)
        << '\t' << v.gaze(r.gaze) << '\t' << (r.ok ? "ok" : "not_ok") << '\t' << v.action(r.action)
        << '\t' << (r.predicted ? v.gesture(*r.predicted) : "") << '\t'
        << pil::module_name(r.module) << '\t' << source_name(r.source) << '\t'
        << (r.meant_gesture >= 0 ? v.gesture(r.meant_gesture) : "") << '\t'
        << kFeedback[r.shown_feedback + 1] << '\t';
    for (std::size_t i = 0; i < r.detected.size(); ++i)
      out << (i ? ";" : "") << detected_label(r.detected[i], v);
    char times[64];
    std::snprintf(times, sizeof times, "\t%.3f\t%.3f", r.start_s, r.end_s);
    out << '\t' << r.note << times << '\n';
  }
}

}  // namespace loop
