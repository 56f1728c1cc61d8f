// learnt.json: what a policy learnt (pil::Knowledge) as JSON, to start a later task from it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "pil/knowledge.h"

namespace app {

nlohmann::json knowledge_to_json(const pil::Knowledge& k);
// throws InputError naming the file and the field
pil::Knowledge knowledge_from_json(const nlohmann::json& j, const std::string& file);
pil::Knowledge load_knowledge(const std::string& file);

}  // namespace app
