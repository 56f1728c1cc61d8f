// libFuzzer target: any bytes as a learnt.json, read and then given to a PIL and an IRL policy
// of the paper's vocabulary. Bad input must end as app::InputError, or std::invalid_argument
// from Policy::load (another vocabulary: exit status 2 in pilsim); anything else is a bug.
// Built by tools/fuzz.sh (CMake option PILSIM_FUZZ, clang, ASan + UBSan).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/json_reader.h"
#include "app/knowledge_json.h"
#include "pil/chooser.h"
#include "pil/policy.h"
#include "pil/vocabulary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pil::Knowledge k;
  try {
    k = app::knowledge_from_json(app::parse_json_text(text, "learnt.json"), "learnt.json");
  } catch (const app::InputError& e) {
    if (std::string(e.what()).size() > 4096) __builtin_trap();
    return 0;
  }
  static const pil::Vocabulary vocab = pil::Vocabulary::paper();
  for (const char* method : {"pil2", "irl1"}) {
    pil::RngChooser chooser(pil::Rng(1));
    auto policy = pil::make_policy(method, vocab, chooser, {});
    try {
      policy->load(k);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
