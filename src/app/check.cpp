#include "app/check.h"

#include <algorithm>
#include <cstdio>

#include "app/outputs.h"

namespace app {
namespace {

std::string num(double v) {
  char buf[64];
  if (v == static_cast<long long>(v))
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

const loop::TraceRow* row_at(const loop::EpisodeResult& r, int step) {
  for (const auto& row : r.trace)
    if (row.t == step) return &row;
  return nullptr;
}

}  // namespace

CheckOutcome evaluate(const Scenario& sc, const loop::EpisodeResult& r,
                      const std::vector<std::pair<std::string, double>>& world) {
  CheckOutcome out;
  const pil::Vocabulary& v = sc.vocab.vocab();
  auto line = [&](bool ok, const std::string& what, const std::string& got) {
    ++out.checked;
    if (!ok) ++out.missed;
    out.report += (ok ? "  ok    " : "  MISS  ") + what + (ok ? "" : "\n          got: ") +
                  (ok ? "" : got) + "\n";
  };

  if (sc.expect.empty()) {
    ++out.missed;
    ++out.checked;
    out.report += "  MISS  the scenario has no expect block: nothing to check\n";
    return out;
  }
  if (sc.expect.all_legs_delivered) {
    const bool want = *sc.expect.all_legs_delivered;
    line(r.completed == want, std::string(want ? "all legs delivered" : "not all legs delivered"),
         num(r.counters.legs_delivered) + "/" + num(r.counters.legs_total) + " delivered" +
             (r.stop_reason.empty() ? "" : " (" + r.stop_reason + ")"));
  }
  if (sc.expect.all_legs_accounted) {
    const bool want = *sc.expect.all_legs_accounted;
    const auto& c = r.counters;
    const bool all = c.legs_delivered + c.legs_lost == c.legs_total;
    line(all == want, want ? "every leg accounted for (delivered + lost = total)"
                           : "not every leg accounted for",
         num(c.legs_delivered) + " delivered + " + num(c.legs_lost) + " lost of " +
             num(c.legs_total) + (r.stop_reason.empty() ? "" : " (" + r.stop_reason + ")"));
  }
  for (const auto& b : sc.expect.metrics) {
    const auto& wn = world_metric_names();
    const bool of_world = std::find(wn.begin(), wn.end(), b.metric) != wn.end();
    const auto w = std::find_if(world.begin(), world.end(),
                                [&](const auto& kv) { return kv.first == b.metric; });
    if (of_world && w == world.end()) {
      line(false, b.metric, "no such metric: it comes from the physical world (--world physical)");
      continue;
    }
    const double got = of_world ? w->second : metric_value(r, b.metric);
    const bool ok = (!b.min || got >= *b.min) && (!b.max || got <= *b.max);
    std::string what = b.metric;
    if (b.min && b.max)
      what += " in [" + num(*b.min) + ", " + num(*b.max) + "]";
    else if (b.min)
      what += " >= " + num(*b.min);
    else
      what += " <= " + num(*b.max);
    line(ok, what + (ok ? " (" + num(got) + ")" : ""), num(got));
  }
  for (const auto& l : sc.expect.learnt) {
    // learnt = accepted at least once in a state with that gesture, by that step
    int first = -1;
    for (const auto& row : r.trace)
      if (row.ok && row.s.g == l.gesture && row.action == l.action) {
        first = row.t;
        break;
      }
    line(first >= 0 && first <= l.by_step,
         v.gesture(l.gesture) + " -> " + v.action(l.action) + " learnt by step " + num(l.by_step) +
             (first >= 0 ? " (step " + num(first) + ")" : ""),
         first < 0 ? std::string("never accepted") : "first accepted at step " + num(first));
  }
  for (const auto& p : sc.expect.predictions) {
    const loop::TraceRow* row = row_at(r, p.step);
    const bool ok = row && row->predicted && *row->predicted == p.gesture;
    line(ok, "prediction after step " + num(p.step) + " is " + v.gesture(p.gesture),
         !row             ? std::string("no step ") + num(p.step)
         : row->predicted ? v.gesture(*row->predicted)
                          : std::string("no prediction"));
  }
  for (const auto& e : sc.expect.rows) {
    const loop::TraceRow* row = row_at(r, e.step);
    const bool ok = row && row->action == e.action && (!e.ok || row->ok == *e.ok);
    std::string what = "step " + num(e.step) + " announces " + v.action(e.action);
    if (e.ok) what += std::string(" and gets ") + (*e.ok ? "ok" : "not_ok");
    line(ok, what,
         !row ? std::string("no step ") + num(e.step)
              : v.action(row->action) + ", " + (row->ok ? "ok" : "not_ok"));
  }
  return out;
}

}  // namespace app
