// Reading JSON input that a user wrote: every value is checked, every unknown field is an
// error, and every error names the file, the JSON path and the expected form.
#pragma once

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
  int integer(const char* key, int fallback, int min, int max);
  bool boolean(const char* key, bool fallback);
  std::string string(const char* key, const std::string& fallback);
  std::vector<std::string> strings(const char* key, const std::vector<std::string>& fallback);
  std::vector<double> numbers(const char* key, const std::vector<double>& fallback);
  bool has(const char* key) const { return j_.contains(key); }
  // a sub-object (empty object if absent)
  JsonReader object(const char* key);
  // the raw value (marked as read)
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
  static const nlohmann::json kEmpty;
};

// parses a file into JSON; throws InputError naming the file and the parse position
nlohmann::json load_json_file(const std::string& file);

}  // namespace app
