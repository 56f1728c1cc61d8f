#include "app/learning.h"

#include <cstdlib>
#include <sstream>

#include "app/sweep.h"

namespace app {
namespace {

// "delivered leg N ...": N, or -1 when the note reports no delivery
int delivered_leg(const std::string& note) {
  static const std::string kPrefix = "delivered leg ";
  if (note.rfind(kPrefix, 0) != 0) return -1;
  return std::atoi(note.c_str() + kPrefix.size());
}

void add_row(LegCounts& leg, const loop::TraceRow& row) {
  ++leg.rows;
  for (const auto& d : row.detected) {
    if (d.kind == task::Sign::Kind::instruction)
      ++leg.instruction_gestures;
    else
      ++leg.feedback_gestures;
  }
  const bool failed = row.note.rfind("failed: ", 0) == 0;
  if (!row.ok) ++leg.rejections;
  if (row.ok && !failed) ++leg.manipulations;
  // a step that went on from a prediction: the row's source stays `predicted` unless the
  // user showed the predicted gesture anyway (then it is `shown`, and no rejection counts)
  if (row.went_on) ++leg.predictions_used;
  if (row.source == loop::Source::predicted && !row.ok) ++leg.predictions_rejected;
}

}  // namespace

LegCounts& LegCounts::operator+=(const LegCounts& o) {
  rows += o.rows;
  instruction_gestures += o.instruction_gestures;
  feedback_gestures += o.feedback_gestures;
  rejections += o.rejections;
  manipulations += o.manipulations;
  predictions_used += o.predictions_used;
  predictions_rejected += o.predictions_rejected;
  return *this;
}

std::vector<LegCounts> learning_curve(const std::vector<loop::TraceRow>& trace) {
  std::vector<LegCounts> out;
  LegCounts cur;
  for (const auto& row : trace) {
    add_row(cur, row);
    const int id = row.ok ? delivered_leg(row.note) : -1;
    if (id >= 0) {
      cur.leg = static_cast<int>(out.size()) + 1;
      cur.leg_id = id;
      cur.delivered = true;
      out.push_back(cur);
      cur = LegCounts{};
    }
  }
  if (cur.rows > 0) {
    cur.leg = static_cast<int>(out.size()) + 1;
    out.push_back(cur);
  }
  return out;
}

std::string learning_csv(const std::vector<LegCounts>& legs) {
  std::ostringstream s;
  s << "leg,leg_id,delivered,rows,gestures,instruction_gestures,feedback_gestures,rejections,"
       "manipulations,predictions_used,predictions_rejected\n";
  for (const auto& l : legs)
    s << l.leg << ',' << l.leg_id << ',' << (l.delivered ? 1 : 0) << ',' << l.rows << ','
      << l.gestures() << ',' << l.instruction_gestures << ',' << l.feedback_gestures << ','
      << l.rejections << ',' << l.manipulations << ',' << l.predictions_used << ','
      << l.predictions_rejected << '\n';
  return s.str();
}

std::vector<MeanLeg> mean_curves(const SweepResult& r) {
  std::vector<MeanLeg> out;
  // episodes are grouped by cell (method-major, then condition): walk each run of equal cells
  for (size_t i = 0; i < r.episodes.size();) {
    size_t j = i;
    size_t legs = 0;
    while (j < r.episodes.size() && r.episodes[j].method == r.episodes[i].method &&
           r.episodes[j].detection_rate == r.episodes[i].detection_rate &&
           r.episodes[j].noise_scale == r.episodes[i].noise_scale) {
      size_t delivered = 0;
      for (const auto& l : r.episodes[j].legs) delivered += l.delivered ? 1 : 0;
      legs = std::max(legs, delivered);
      ++j;
    }
    for (size_t k = 0; k < legs; ++k) {
      MeanLeg m;
      m.method = r.episodes[i].method;
      m.detection_rate = r.episodes[i].detection_rate;
      m.noise_scale = r.episodes[i].noise_scale;
      m.leg = static_cast<int>(k) + 1;
      for (size_t e = i; e < j; ++e) {
        const auto& ls = r.episodes[e].legs;
        if (k >= ls.size() || !ls[k].delivered) continue;
        const LegCounts& l = ls[k];
        ++m.episodes;
        m.gestures += l.gestures();
        m.instruction_gestures += l.instruction_gestures;
        m.feedback_gestures += l.feedback_gestures;
        m.rejections += l.rejections;
        m.predictions_used += l.predictions_used;
        m.predictions_rejected += l.predictions_rejected;
        m.rows += l.rows;
      }
      const double n = m.episodes;
      for (double* v : {&m.gestures, &m.instruction_gestures, &m.feedback_gestures, &m.rejections,
                        &m.predictions_used, &m.predictions_rejected, &m.rows})
        *v /= n;
      out.push_back(m);
    }
    i = j;
  }
  return out;
}

std::string mean_curves_csv(const std::vector<MeanLeg>& curves) {
  std::ostringstream s;
  // the condition column: detection_rate, or noise_scale in a noise-scale grid
  const bool by_noise = !curves.empty() && curves.front().noise_scale >= 0.0;
  s << "method," << (by_noise ? "noise_scale" : "detection_rate")
    << ",leg,episodes,gestures_mean,instruction_gestures_mean,"
       "feedback_gestures_mean,rejections_mean,predictions_used_mean,"
       "predictions_rejected_mean,rows_mean\n";
  for (const auto& m : curves)
    s << m.method << ',' << fmt(by_noise ? m.noise_scale : m.detection_rate) << ',' << m.leg << ',' << m.episodes << ','
      << fmt(m.gestures) << ',' << fmt(m.instruction_gestures) << ',' << fmt(m.feedback_gestures)
      << ',' << fmt(m.rejections) << ',' << fmt(m.predictions_used) << ','
      << fmt(m.predictions_rejected) << ',' << fmt(m.rows) << '\n';
  return s.str();
}

}  // namespace app
