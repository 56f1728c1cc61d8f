// Strict reading of what a user types on the command line or writes in a scenario: a value
// is taken whole or rejected (no leading spaces, no trailing junk, no wrap-around, no NaN),
// and an output folder is checked before any work starts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace app {

// "12" -> 12; nullopt for "-1", "+1", " 1", "1x", "" or a value beyond 2^64 - 1
std::optional<std::uint64_t> strict_u64(const std::string& s);
// "0.5" -> 0.5; nullopt for "nan", "inf", " 0.5", "0.5x", "", "0x1p-1" or out of range
std::optional<double> strict_double(const std::string& s);
// a method name as pil::is_known_method takes it, written the one way: pil2, pil1, reactive,
// oracle, irl1, irl2, irl1@A, irl2@A with A a plain decimal in (0, 1] ("irl1@ 0.5" is not)
bool canonical_method(const std::string& s);
extern const char* const kMethodForms;  // "pil2, pil1, reactive, oracle, irl1[@alpha] or ..."

// "a,b,c" -> {"a", "b", "c"}; throws InputError naming `option` for an empty list or item
std::vector<std::string> split_list(const std::string& s, const std::string& option);

// throws InputError (exit status 2) naming `option` when `dir` cannot be an output folder: it
// exists and is not a folder, or it (or the nearest folder above it that exists) is not
// writable. Creates nothing.
void check_out_dir(const std::string& dir, const std::string& option);

}  // namespace app
