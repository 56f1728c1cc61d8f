#include "loop/timeline.h"

#include <cstdio>

namespace loop {

TimelineEvent& Timeline::add(int row, double start_s, double end_s, std::string event) {
  TimelineEvent& e = events_.emplace_back();
  e.row = row;
  e.start_s = start_s;
  e.end_s = end_s;
  e.event = std::move(event);
  e.images = std::move(pending_);
  pending_.clear();
  return e;
}

void Timeline::images(const std::vector<std::string>& files) {
  std::vector<std::string>& to = in_call_ || events_.empty() ? pending_ : events_.back().images;
  to.insert(to.end(), files.begin(), files.end());
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string json_number(double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  return buf;
}

std::string json_bool(bool b) { return b ? "true" : "false"; }

void write_timeline_jsonl(std::ostream& out, const std::vector<TimelineEvent>& events) {
  for (const TimelineEvent& e : events) {
    out << "{\"row\": " << e.row << ", \"start_s\": " << json_number(e.start_s)
        << ", \"end_s\": " << json_number(e.end_s) << ", \"event\": " << json_string(e.event);
    for (const auto& [k, v] : e.fields) out << ", " << json_string(k) << ": " << v;
    out << ", \"images\": [";
    for (std::size_t i = 0; i < e.images.size(); ++i)
      out << (i ? ", " : "") << json_string(e.images[i]);
    out << "]}\n";
  }
}

}  // namespace loop
