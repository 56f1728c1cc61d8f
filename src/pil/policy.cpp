#include "pil/policy.h"

#include <cstdlib>
#include <stdexcept>

#include "pil/pil_policy.h"
#include "pil/q_learning_policy.h"

namespace pil {

const char* module_name(Module m) {
  switch (m) {
    case Module::association:
      return "association";
    case Module::exploration:
      return "exploration";
    case Module::anticipation:
      return "anticipation";
    case Module::q_learning:
      return "q_learning";
  }
  return "?";
}

namespace {

// "irl1@0.9" -> ("irl1", 0.9); "irl2" -> ("irl2", 0.3)
bool parse_irl(const std::string& method, std::string& base, double& alpha) {
  const auto at = method.find('@');
  base = method.substr(0, at);
  alpha = 0.3;
  if (base != "irl1" && base != "irl2") return false;
  if (at == std::string::npos) return true;
  const std::string num = method.substr(at + 1);
  char* end = nullptr;
  alpha = std::strtod(num.c_str(), &end);
  return !num.empty() && end && *end == '\0' && alpha > 0.0 && alpha <= 1.0;
}

}  // namespace

bool is_known_method(const std::string& method) {
  if (method == "pil2" || method == "pil1" || method == "reactive" || method == "oracle")
    return true;
  std::string base;
  double alpha;
  return parse_irl(method, base, alpha);
}

std::vector<std::string> paper_methods() {
  return {"reactive", "irl1@0.3", "irl1@0.9", "irl2@0.3", "irl2@0.9", "pil1", "pil2", "oracle"};
}

std::unique_ptr<Policy> make_policy(const std::string& method, const Vocabulary& vocab,
                                    Chooser& chooser,
                                    const std::vector<std::vector<int>>& meanings) {
  PilPolicy::Options o;
  if (method == "pil2") {
    o = {true, true, true};
  } else if (method == "pil1") {
    o = {false, true, true};
  } else if (method == "reactive") {
    o = {false, false, false};
  } else if (method == "oracle") {
    o = {true, true, true};
    auto p = std::make_unique<PilPolicy>(method, vocab, chooser, o);
    p->add_meanings(meanings);
    return p;
  } else {
    std::string base;
    double alpha;
    if (!parse_irl(method, base, alpha))
      throw std::invalid_argument("unknown method '" + method +
                                  "' (expected pil2, pil1, reactive, oracle, irl1[@alpha], "
                                  "irl2[@alpha])");
    const double gamma = base == "irl1" ? 0.75 : 0.0;
    return std::make_unique<QLearningPolicy>(method, vocab, chooser, alpha, gamma);
  }
  return std::make_unique<PilPolicy>(method, vocab, chooser, o);
}

}  // namespace pil
