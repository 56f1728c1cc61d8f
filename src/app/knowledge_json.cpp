#include "app/knowledge_json.h"

#include "app/json_reader.h"

namespace app {
namespace {

int index_in(const std::vector<std::string>& names, const nlohmann::json& v,
             const std::string& file, const std::string& path) {
  if (v.is_string())
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == v.get<std::string>()) return static_cast<int>(i);
  throw InputError(file + ": " + path + ": expected a name of the vocabulary, got " + excerpt(v));
}

std::int64_t count_in(const nlohmann::json& v, const std::string& file, const std::string& path) {
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
    throw InputError(file + ": " + path + ": expected a count >= 0, got " + excerpt(v));
  return v.get<std::int64_t>();
}

}  // namespace

nlohmann::json knowledge_to_json(const pil::Knowledge& k) {
  nlohmann::json j;
  j["format"] = "pilsim-learnt-1";
  j["method"] = k.method;
  j["gestures"] = k.gestures;
  j["actions"] = k.actions;
  j["hand_states"] = k.hand_states;
  // cells by name, so a reader needs no index tables
  j["table"] = nlohmann::json::array();
  for (const auto& c : k.table)
    j["table"].push_back({{"g", k.gestures[c.g]},
                          {"a", k.actions[c.a]},
                          {"h", k.hand_states[c.h]},
                          {"next", k.actions[c.a_next]},
                          {"count", c.count},
                          {"ok", c.ok}});
  j["history"] = nlohmann::json::array();
  for (const auto& c : k.history)
    j["history"].push_back({{"g", k.gestures[c.g]},
                            {"a", k.actions[c.a]},
                            {"h", k.hand_states[c.h]},
                            {"next", k.actions[c.a_next]},
                            {"g_next", k.gestures[c.g_next]},
                            {"n", c.n}});
  j["q"] = nlohmann::json::array();
  for (const auto& c : k.q)
    j["q"].push_back({{"g", k.gestures[c.g]},
                      {"a", k.actions[c.a]},
                      {"h", k.hand_states[c.h]},
                      {"next", k.actions[c.a_next]},
                      {"q", c.q}});
  return j;
}

pil::Knowledge knowledge_from_json(const nlohmann::json& j, const std::string& file) {
  JsonReader r(j, file, "");
  if (r.string("format", "") != "pilsim-learnt-1") r.fail("format", "\"pilsim-learnt-1\"");
  pil::Knowledge k;
  k.method = r.string("method", "");
  k.gestures = r.strings("gestures", {});
  k.actions = r.strings("actions", {});
  k.hand_states = r.strings("hand_states", {});
  auto cells = [&](const char* key, auto each) {
    const nlohmann::json& arr = r.raw(key);
    if (!r.has(key)) return;
    if (!arr.is_array()) r.fail(key, "an array");
    for (size_t i = 0; i < arr.size(); ++i) {
      const std::string path = "/" + std::string(key) + "/" + std::to_string(i);
      JsonReader c(arr[i], file, path);
      auto name = [&](const char* f, const std::vector<std::string>& names) {
        return index_in(names, c.raw(f), file, path + "/" + f);
      };
      each(c, name, path);
      c.finish();
    }
  };
  cells("table", [&](JsonReader& c, auto name, const std::string& path) {
    pil::Knowledge::TableCell t{name("g", k.gestures),
                                name("a", k.actions),
                                name("h", k.hand_states),
                                name("next", k.actions),
                                count_in(c.raw("count"), file, path + "/count"),
                                count_in(c.raw("ok"), file, path + "/ok")};
    if (t.ok > t.count) c.fail("ok", "at most count");
    k.table.push_back(t);
  });
  cells("history", [&](JsonReader& c, auto name, const std::string& path) {
    k.history.push_back({name("g", k.gestures), name("a", k.actions), name("h", k.hand_states),
                         name("next", k.actions), name("g_next", k.gestures),
                         count_in(c.raw("n"), file, path + "/n")});
  });
  cells("q", [&](JsonReader& c, auto name, const std::string&) {
    k.q.push_back({name("g", k.gestures), name("a", k.actions), name("h", k.hand_states),
                   name("next", k.actions), c.number("q", 0.0)});
  });
  r.finish();
  return k;
}

pil::Knowledge load_knowledge(const std::string& file) {
  return knowledge_from_json(load_json_file(file, kMaxLearntBytes), file);
}

}  // namespace app
