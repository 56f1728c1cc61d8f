// Text to JSON for input a user wrote: the file is checked before it is read (a folder, a
// device, a file too large), and the parse rejects what nlohmann's parser lets through or
// reports without a file: nesting deeper than kMaxJsonDepth, a key given twice in one object,
// a number out of a double's range. Every error names the file and the JSON path.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "app/json_reader.h"

namespace app {
namespace {

using json = nlohmann::json;

// a message quoted from elsewhere (nlohmann's, which may repeat a huge token), cut short
std::string shortened(const std::string& s, std::size_t max = 200) {
  if (s.size() <= max) return s;
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "...";
}

// where the parser is: one frame per open object (its current key) or array (its index)
class PathTracker {
 public:
  PathTracker(const std::string& file) : file_(file) {}

  bool on_event(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth))
          throw InputError(file_ + ": " + path() + ": expected at most " +
                           std::to_string(kMaxJsonDepth) +
                           " levels of nested objects and arrays");
        frames_.push_back({event == json::parse_event_t::object_start, {}, 0, {}});
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        f.has_key = true;
        if (!f.keys.insert(f.key).second)
          throw InputError(file_ + ": " + path() +
                           ": duplicate key (each field may be given once)");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        next_item();
        break;
      case json::parse_event_t::value:
        next_item();
        break;
    }
    return true;
  }

  // the JSON pointer of the value being parsed; a deep one shortened in the middle
  std::string path() const {
    std::vector<std::string> parts;
    for (const Frame& f : frames_) {
      if (f.object && f.has_key)
        parts.push_back(escaped(f.key));
      else if (!f.object)
        parts.push_back(std::to_string(f.index));
    }
    if (parts.empty()) return "/";
    std::string p;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts.size() > 12 && i == 6) {
        p += "/... (" + std::to_string(parts.size()) + " levels)";
        i = parts.size() - 3;
        continue;
      }
      p += "/" + parts[i];
    }
    return p;
  }

 private:
  struct Frame {
    bool object;
    std::string key;
    std::size_t index;
    std::set<std::string> keys;
    bool has_key = false;
  };
  void next_item() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  static std::string escaped(const std::string& key) {
    std::string out;
    for (char c : shortened(key, 60)) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
  }
  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  PathTracker where(file);
  try {
    return json::parse(
        text, [&](int d, json::parse_event_t e, json& p) { return where.on_event(d, e, p); });
  } catch (const json::parse_error& e) {
    // the message repeats the bytes last read: control and non-ASCII bytes shown as '?'
    std::string what = shortened(e.what());
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    throw InputError(file + ": not valid JSON (" + what + ")");
  } catch (const json::out_of_range& e) {
    // 406: a number that overflows a double (1e400); the only out_of_range of parsing
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string token =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : what;
    throw InputError(file + ": " + where.path() +
                     ": expected a number within a double's range (about 1.8e308), got " +
                     shortened(token, 40));
  } catch (const json::exception& e) {
    throw InputError(file + ": not valid JSON (" + shortened(e.what()) + ")");
  }
}

json load_json_file(const std::string& file, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw InputError(file + ": cannot open the file (no such file)");
  if (fs::is_directory(st)) throw InputError(file + ": is a folder, expected a JSON file");
  if (!fs::is_regular_file(st))
    throw InputError(file + ": is not a regular file (a device, a pipe or a socket), expected a "
                            "JSON file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw InputError(file + ": cannot open the file (" + ec.message() + ")");
  if (size > max_bytes)
    throw InputError(file + ": is " + std::to_string(size) + " bytes, expected a JSON file of at "
                     "most " + std::to_string(max_bytes) + " bytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file (permission denied?)");
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file + ": cannot read the file");
  return parse_json_text(text, file);
}

}  // namespace app
