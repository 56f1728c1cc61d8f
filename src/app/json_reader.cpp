#include "app/json_reader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace app {

const nlohmann::json JsonReader::kEmpty = nlohmann::json::object();

JsonReader::JsonReader(const nlohmann::json& j, std::string file, std::string path)
    : j_(j), file_(std::move(file)), path_(std::move(path)) {
  if (!j_.is_object()) fail_here("an object");
}

void JsonReader::fail(const std::string& key, const std::string& expected) const {
  std::string got;
  if (j_.contains(key)) got = ", got " + j_.at(key).dump();
  throw InputError(file_ + ": " + path_of(key) + ": expected " + expected + got);
}

void JsonReader::fail_here(const std::string& expected) const {
  throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": expected " + expected +
                   ", got " + j_.dump());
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

int JsonReader::integer(const char* key, int fallback, int min, int max) {
  const auto* v = get(key);
  if (!v) return fallback;
  if (!v->is_number_integer() || v->get<long long>() < min || v->get<long long>() > max)
    fail(key, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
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
  return v ? *v : kEmpty;
}

void JsonReader::finish() const {
  for (const auto& [key, value] : j_.items()) {
    if (!read_.count(key)) {
      std::ostringstream known;
      bool first = true;
      for (const auto& k : read_) known << (first ? "" : ", ") << k, first = false;
      throw InputError(file_ + ": " + path_of(key) + ": unknown field (known here: " + known.str() +
                       ")");
    }
  }
}

nlohmann::json load_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace app
