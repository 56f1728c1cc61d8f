#include "app/strict_parse.h"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "app/json_reader.h"
#include "pil/policy.h"

namespace app {

const char* const kMethodForms =
    "pil2, pil1, reactive, oracle, irl1[@alpha] or irl2[@alpha] (alpha in (0, 1])";

std::optional<std::uint64_t> strict_u64(const std::string& s) {
  if (s.empty() || s.size() > 20) return std::nullopt;
  for (char c : s)
    if (c < '0' || c > '9') return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> strict_double(const std::string& s) {
  if (s.empty() || s.size() > 64) return std::nullopt;
  for (char c : s)  // digits, one sign, a point, an exponent: nothing else (no nan, inf, hex)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E' || c == '+'))
      return std::nullopt;
  if (s[0] == '+') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool canonical_method(const std::string& s) {
  if (!pil::is_known_method(s)) return false;
  const auto at = s.find('@');
  if (at == std::string::npos) return true;
  const std::string alpha = s.substr(at + 1);
  // a plain decimal: digits with at most one point, no sign, no exponent
  if (alpha.empty() || alpha.front() == '.' || alpha.back() == '.') return false;
  int points = 0;
  for (char c : alpha) {
    if (c == '.')
      ++points;
    else if (c < '0' || c > '9')
      return false;
  }
  return points <= 1;
}

std::vector<std::string> split_list(const std::string& s, const std::string& option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (out.back().empty())
      throw InputError(option + ": expected a comma-separated list without empty items, got '" +
                       s.substr(0, 80) + "'");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

namespace {

// whether a file can be made in `dir`: made and removed at once (access() says yes to root on
// a read-only file system or /proc)
bool can_write_in(const std::filesystem::path& dir) {
  const std::string probe = (dir / (".pilsim-probe-" + std::to_string(getpid()))).string();
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  close(fd);
  unlink(probe.c_str());
  return true;
}

}  // namespace

void check_out_dir(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InputError(option + ": expected a folder, got ''");
  std::error_code ec;
  const fs::path p = fs::absolute(dir, ec);
  if (ec) throw InputError(option + ": " + dir + ": " + ec.message());
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw InputError(option + ": " + dir + ": exists and is not a folder");
    if (!can_write_in(p)) throw InputError(option + ": " + dir + ": the folder is not writable");
    return;
  }
  // the nearest folder above that exists decides whether the folder can be made
  fs::path up = p.parent_path();
  while (!fs::exists(up, ec) && up != up.root_path()) up = up.parent_path();
  if (!fs::is_directory(up, ec))
    throw InputError(option + ": " + dir + ": " + up.string() + " is not a folder");
  if (!can_write_in(up))
    throw InputError(option + ": " + dir + ": cannot create the folder (" + up.string() +
                     " is not writable)");
}

}  // namespace app
