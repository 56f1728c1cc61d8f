#include "app/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace app {

const nlohmann::json JsonReader::kEmpty = nlohmann::json::object();
const nlohmann::json JsonReader::kNull = nullptr;

namespace {

// appends at most `budget` characters of v to out, nesting shown `depth` levels deep
void excerpt_into(const nlohmann::json& v, std::string& out, std::size_t budget, int depth) {
  auto room = [&] { return out.size() < budget; };
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    std::size_t cut = std::min<std::size_t>(s.size(), 40);
    while (cut < s.size() && cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    out += nlohmann::json(s.substr(0, cut))
               .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (cut < s.size()) out += "... (a string of " + std::to_string(s.size()) + " bytes)";
  } else if (v.is_object() || v.is_array()) {
    const bool obj = v.is_object();
    if (v.empty()) {
      out += obj ? "{}" : "[]";
      return;
    }
    if (depth <= 0) {
      out += obj ? "{...}" : "[...]";
      return;
    }
    out += obj ? "{" : "[";
    std::size_t n = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++n) {
      if (!room() || n == 4) {
        out += "... (" + std::to_string(v.size()) + (obj ? " fields)" : " items)");
        break;
      }
      if (n) out += ", ";
      if (obj) out += nlohmann::json(it.key().substr(0, 40)).dump() + ": ";
      excerpt_into(*it, out, budget, depth - 1);
    }
    out += obj ? "}" : "]";
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string excerpt(const nlohmann::json& v, std::size_t max) {
  std::string out;
  excerpt_into(v, out, max, 3);
  return out;
}

JsonReader::JsonReader(const nlohmann::json& j, std::string file, std::string path)
    : j_(j), file_(std::move(file)), path_(std::move(path)) {
  if (!j_.is_object()) fail_here("an object");
}

void JsonReader::fail(const std::string& key, const std::string& expected) const {
  std::string got;
  if (j_.contains(key)) got = ", got " + excerpt(j_.at(key));
  throw InputError(file_ + ": " + path_of(key) + ": expected " + expected + got);
}

void JsonReader::fail_here(const std::string& expected) const {
  throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": expected " + expected +
                   ", got " + excerpt(j_));
}

const nlohmann::json* JsonReader::get(const char* key) {
  read_.insert(key);
  if (!j_.contains(key)) return nullptr;
  return &j_.at(key);
}

double JsonReader::number(const char* key, double fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_number() || !std::isfinite(v->get<double>())) fail(key, "a finite number");
  return v->get<double>();
}

double JsonReader::probability(const char* key, double fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_number() || !(v->get<double>() >= 0.0 && v->get<double>() <= 1.0))
    fail(key, "a probability in [0, 1]");
  return v->get<double>();
}

double JsonReader::non_negative(const char* key, double fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_number() || !std::isfinite(v->get<double>()) || v->get<double>() < 0.0)
    fail(key, "a number >= 0");
  return v->get<double>();
}

double JsonReader::ranged(const char* key, double fallback, double min, double max,
                          const std::string& expected) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_number() || !(v->get<double>() >= min && v->get<double>() <= max))
    fail(key, expected);
  return v->get<double>();
}

double JsonReader::seconds(const char* key, double fallback) {
  return ranged(key, fallback, 0.0, kMaxSeconds, "a duration in [0, 3600] seconds");
}

int JsonReader::integer(const char* key, int fallback, int min, int max) {
  const auto* v = get(key);
  if (!v) return fallback;
  // an unsigned value beyond long long's range is out of range, never wrapped
  const bool huge = v->is_number_unsigned() &&
                    v->get<std::uint64_t>() > static_cast<std::uint64_t>(max > 0 ? max : 0);
  const bool ok = v->is_number_integer() && !huge && v->get<long long>() >= min &&
                  v->get<long long>() <= max;
  if (!ok) fail(key, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return static_cast<int>(v->get<long long>());
}

bool JsonReader::boolean(const char* key, bool fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "true or false");
  return v->get<bool>();
}

std::string JsonReader::string(const char* key, const std::string& fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "a string");
  return v->get<std::string>();
}

std::vector<std::string> JsonReader::strings(const char* key,
                                             const std::vector<std::string>& fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *v) {
    if (!e.is_string()) fail(key, "an array of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::vector<double> JsonReader::numbers(const char* key, const std::vector<double>& fallback) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "an array of numbers");
  std::vector<double> out;
  for (const auto& e : *v) {
    if (!e.is_number() || !std::isfinite(e.get<double>())) fail(key, "an array of numbers");
    out.push_back(e.get<double>());
  }
  return out;
}

JsonReader JsonReader::object(const char* key) {
  const auto* v = get(key);
  if (!v) return JsonReader(kEmpty, file_, path_of(key));
  if (!v->is_object()) fail(key, "an object");
  return JsonReader(*v, file_, path_of(key));
}

const nlohmann::json& JsonReader::raw(const char* key) {
  const auto* v = get(key);
  return v ? *v : kNull;
}

void JsonReader::finish() const {
  for (const auto& [key, value] : j_.items()) {
    if (!read_.count(key)) {
      std::ostringstream known;
      bool first = true;
      for (const auto& k : read_) known << (first ? "" : ", ") << k, first = false;
      throw InputError(file_ + ": " + path_of(key.substr(0, 60)) + ": unknown field" +
                       (read_.empty() ? std::string(" (this object takes no fields)")
                                      : " (known here: " + known.str() + ")"));
    }
  }
}

}  // namespace app
