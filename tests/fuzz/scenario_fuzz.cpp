// libFuzzer target: any bytes as a scenario file. Bad input must end as app::InputError (exit
// status 2 in pilsim); anything else escaping, a crash, a leak or undefined behaviour is a bug.
// Built by tools/fuzz.sh (CMake option PILSIM_FUZZ, clang, ASan + UBSan).
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/json_reader.h"
#include "app/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const app::Scenario sc = app::parse_scenario(app::parse_json_text(text, "fuzz.json"), "fuzz.json");
    // what a valid scenario promises to the rest of the program
    if (sc.sweep.methods.empty() || sc.sweep.rates.empty()) __builtin_trap();
  } catch (const app::InputError& e) {
    // messages quote excerpts, never whole values
    if (std::string(e.what()).size() > 4096) __builtin_trap();
  }
  return 0;
}
