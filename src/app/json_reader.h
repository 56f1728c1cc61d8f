// Reading JSON input that a user wrote: every value is checked, every unknown field is an
// error, and every error names the file, the JSON path and the expected form.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

// bad input: the program reports it and exits with status 2
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a view of one JSON object at a path, that remembers which fields were read
class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string file, std::string path);

  // reads an optional field; throws InputError if present with the wrong form
  double number(const char* key, double fallback);
  double probability(const char* key, double fallback);
  double non_negative(const char* key, double fallback);
  // a number in [min, max]; `expected` names the form in the message
  double ranged(const char* key, double fallback, double min, double max,
                const std::string& expected);
  // a duration in [0, kMaxSeconds] seconds
  double seconds(const char* key, double fallback);
  int integer(const char* key, int fallback, int min, int max);
  bool boolean(const char* key, bool fallback);
  std::string string(const char* key, const std::string& fallback);
  std::vector<std::string> strings(const char* key, const std::vector<std::string>& fallback);
  std::vector<double> numbers(const char* key, const std::vector<double>& fallback);
  bool has(const char* key) const { return j_.contains(key); }
  // a sub-object (empty object if absent)
  JsonReader object(const char* key);
  // the raw value (marked as read); null when absent (test has() to tell null from absent)
  const nlohmann::json& raw(const char* key);

  // throws InputError naming the first field that was never read
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  [[noreturn]] void fail_here(const std::string& expected) const;
  std::string path_of(const std::string& key) const { return path_ + "/" + key; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json* get(const char* key);
  const nlohmann::json& j_;
  std::string file_, path_;
  std::set<std::string> read_;
  static const nlohmann::json kEmpty, kNull;
};

// the longest duration a scenario may give (one hour), so that sums over an episode stay finite
inline constexpr double kMaxSeconds = 3600.0;
// the deepest nesting of objects and arrays a JSON input may have
inline constexpr int kMaxJsonDepth = 64;
// the largest scenario file, and the largest learnt.json
inline constexpr std::uintmax_t kMaxScenarioBytes = 4u << 20;
inline constexpr std::uintmax_t kMaxLearntBytes = 64u << 20;

// a short, single-line excerpt of a value for messages: long strings cut, nesting shown to a
// few levels, at most about `max` characters (a bad value is never printed back whole)
std::string excerpt(const nlohmann::json& v, std::size_t max = 80);

// parses a file into JSON (json_parse.cpp); throws InputError naming the file and the parse
// position or JSON path: a folder, a special file, a file over max_bytes, invalid JSON or
// UTF-8, nesting deeper than kMaxJsonDepth, a duplicate key, a number out of a double's range
nlohmann::json load_json_file(const std::string& file,
                              std::uintmax_t max_bytes = kMaxScenarioBytes);
// the same for text already read (file names the source in messages)
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace app
