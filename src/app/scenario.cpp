#include "app/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "app/strict_parse.h"
#include "pil/policy.h"
#include "plan/arm_planner.h"

namespace app {
namespace {

using task::HandOp;
using task::Move;

Move parse_move(JsonReader& r, const char* key) {
  const std::string s = r.string(key, "none");
  if (s == "none") return Move::none;
  if (s == "object") return Move::object;
  if (s == "human") return Move::human;
  if (s == "location") return Move::location;
  r.fail(key, "one of none, object, human, location");
}

HandOp parse_hand(JsonReader& r, const char* key) {
  const std::string s = r.string(key, "none");
  if (s == "none") return HandOp::none;
  if (s == "open") return HandOp::open;
  if (s == "close") return HandOp::close;
  r.fail(key, "one of none, open, close");
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// "vocabulary": "paper" | "merged" | { gestures, feedback, gazes, ready_gaze, hand_states,
// occupied, actions: [{name, gaze, move, hand}], initial_action }
task::TaskVocabulary parse_vocabulary(JsonReader& top) {
  const nlohmann::json& raw = top.raw("vocabulary");
  if (!top.has("vocabulary")) return task::TaskVocabulary::paper();
  if (raw.is_string()) {
    if (raw == "paper") return task::TaskVocabulary::paper();
    if (raw == "merged") return task::TaskVocabulary::merged();
    top.fail("vocabulary", "\"paper\", \"merged\" or an object");
  }
  JsonReader r(raw, top.file(), top.path_of("vocabulary"));
  const auto gestures = r.strings("gestures", {"pointing", "give_me", "grasp", "release"});
  JsonReader fb = r.object("feedback");
  const std::string ok = fb.string("ok", "thumb_up");
  const std::string not_ok = fb.string("not_ok", "thumb_down");
  fb.finish();
  const auto gazes = r.strings("gazes", {"hand", "object", "palm", "position", "face"});
  const std::string ready = r.string("ready_gaze", "face");
  const auto hands = r.strings("hand_states", {"free", "occupied"});
  const std::string occupied = r.string("occupied", "occupied");

  std::vector<std::string> actions;
  std::vector<int> gaze_of;
  std::vector<task::ActionEffect> effects;
  const nlohmann::json& list = r.raw("actions");
  if (!list.is_array() || list.empty()) r.fail("actions", "an array of {name, gaze, move, hand}");
  for (size_t i = 0; i < list.size(); ++i) {
    JsonReader a(list[i], r.file(), r.path_of("actions") + "/" + std::to_string(i));
    actions.push_back(a.string("name", ""));
    if (actions.back().empty()) a.fail("name", "a non-empty action name");
    const std::string gaze = a.string("gaze", "");
    const int e = index_of(gazes, gaze);
    if (e < 0) a.fail("gaze", "one of the gazes (" + joined(gazes) + ")");
    gaze_of.push_back(e);
    effects.push_back({parse_move(a, "move"), parse_hand(a, "hand")});
    a.finish();
  }
  const std::string initial = r.string("initial_action", actions.front());
  r.finish();

  const int ready_i = index_of(gazes, ready);
  if (ready_i < 0)
    throw InputError(r.file() + ": " + r.path_of("ready_gaze") + ": expected one of the gazes (" +
                     joined(gazes) + ")");
  const int occ_i = index_of(hands, occupied);
  if (occ_i < 0)
    throw InputError(r.file() + ": " + r.path_of("occupied") +
                     ": expected one of the hand states (" + joined(hands) + ")");
  const int init_i = index_of(actions, initial);
  if (init_i < 0)
    throw InputError(r.file() + ": " + r.path_of("initial_action") +
                     ": expected one of the actions (" + joined(actions) + ")");
  try {
    pil::Vocabulary v(gestures, ok, not_ok, actions, gazes, gaze_of, ready_i, hands, occ_i);
    return task::TaskVocabulary(std::move(v), effects, init_i);
  } catch (const std::invalid_argument& e) {
    throw InputError(r.file() + ": " + r.path() + ": " + e.what());
  }
}

user::UserProfile parse_user(JsonReader r, const task::TaskVocabulary& tv) {
  const auto& v = tv.vocab();
  user::UserProfile p;
  p.meanings = user::paper_meanings(tv);
  if (r.has("meanings")) {
    JsonReader m = r.object("meanings");
    p.meanings.assign(v.num_gestures(), {});
    for (int g = 0; g < v.num_gestures(); ++g) {
      for (const auto& a : m.strings(v.gesture(g).c_str(), {})) {
        const int ai = v.find_action(a);
        if (ai < 0) m.fail(v.gesture(g), "action names (" + joined(v.actions()) + ")");
        p.meanings[g].push_back(ai);
      }
    }
    m.finish();
  }
  p.palm_prob = r.probability("palm_prob", p.palm_prob);
  for (const auto& d : r.strings("plan", {})) {
    if (d == "palm")
      p.plan.push_back(user::Delivery::palm);
    else if (d == "location")
      p.plan.push_back(user::Delivery::location);
    else
      r.fail("plan", "an array of \"palm\" and \"location\"");
  }
  p.deviation_prob = r.probability("deviation_prob", p.deviation_prob);
  p.thumb_up_when_right = r.probability("thumb_up_when_right", p.thumb_up_when_right);
  p.thumb_down_when_wrong = r.probability("thumb_down_when_wrong", p.thumb_down_when_wrong);
  p.trust = r.probability("trust", p.trust);
  p.gesture_when_wrong = r.probability("gesture_when_wrong", p.gesture_when_wrong);
  p.early_gesture_prob = r.probability("early_gesture_prob", p.early_gesture_prob);
  p.unseen_prob = r.probability("unseen_prob", p.unseen_prob);
  p.busy_prob = r.probability("busy_prob", p.busy_prob);
  p.busy_after_delivery = r.integer("busy_after_delivery", p.busy_after_delivery, 0, 100);
  p.busy_s = r.seconds("busy_s", p.busy_s);
  if (r.has("handover_offset_m")) {
    const std::vector<double> o = r.numbers("handover_offset_m", {});
    if (o.size() != 3 || std::any_of(o.begin(), o.end(), [](double x) {
          return !(std::abs(x) <= 0.1);
        }))
      r.fail("handover_offset_m", "[x, y, z] in metres, each within [-0.1, 0.1]");
    p.handover_offset_m = std::array<double, 3>{o[0], o[1], o[2]};
  }
  p.handover_spread_m = r.non_negative("handover_spread_m", p.handover_spread_m);
  if (p.handover_spread_m > 0.05) r.fail("handover_spread_m", "a spread in [0, 0.05] m");
  r.finish();
  try {
    user::validate(p, tv);
  } catch (const std::invalid_argument& e) {
    throw InputError(r.file() + ": " + r.path() + ": " + e.what());
  }
  return p;
}

// a probability range [lo, hi] that each participant's trait is drawn from
std::array<double, 2> trait_range(JsonReader& r, const char* key, std::array<double, 2> fallback) {
  if (!r.has(key)) return fallback;
  const std::vector<double> v = r.numbers(key, {});
  if (v.size() != 2 || !(v[0] >= 0.0 && v[0] <= v[1] && v[1] <= 1.0))
    r.fail(key, "[min, max], probabilities with min <= max");
  return {v[0], v[1]};
}

Scenario::Study parse_study(JsonReader r) {
  Scenario::Study st;
  st.participants = r.integer("participants", st.participants, 1, 10000);
  st.group_1 = r.integer("group_1", st.participants / 2, 0, st.participants);
  st.reactive = r.string("reactive", st.reactive);
  st.proactive = r.string("proactive", st.proactive);
  for (const char* k : {"reactive", "proactive"})
    if (!pil::is_known_method(k == std::string("reactive") ? st.reactive : st.proactive))
      r.fail(k, "a method name (pil2, pil1, reactive, oracle, irl1[@a], irl2[@a])");
  JsonReader h = r.object("habits");
  st.palm_habits = h.numbers("palm", st.palm_habits);
  if (st.palm_habits.empty() || std::any_of(st.palm_habits.begin(), st.palm_habits.end(),
                                            [](double x) { return !(x >= 0.0 && x <= 1.0); }))
    h.fail("palm", "a non-empty list of palm probabilities in [0, 1]");
  st.thumb_up_when_right = trait_range(h, "thumb_up_when_right", st.thumb_up_when_right);
  st.early_gesture_prob = trait_range(h, "early_gesture_prob", st.early_gesture_prob);
  st.unseen_prob = trait_range(h, "unseen_prob", st.unseen_prob);
  h.finish();
  r.finish();
  return st;
}

user::DetectorModel parse_detector(JsonReader r) {
  user::DetectorModel d;
  d.rate = r.probability("rate", d.rate);
  d.wrong_share = r.probability("wrong_share", d.wrong_share);
  d.threshold = r.number("threshold", d.threshold);
  if (!(d.threshold > 0.0 && d.threshold < 1.0)) r.fail("threshold", "a number in (0, 1)");
  const auto t = r.numbers("time_s", {d.time_min_s, d.time_max_s});
  if (t.size() != 2 || t[0] < 0.0 || t[1] < t[0] || t[1] > kMaxSeconds)
    r.fail("time_s", "[min, max] seconds with 0 <= min <= max <= 3600");
  d.time_min_s = t[0];
  d.time_max_s = t[1];
  r.finish();
  return d;
}

int gesture_index(JsonReader& r, const char* key, const pil::Vocabulary& v) {
  const std::string g = r.string(key, "");
  const int i = v.find_gesture(g);
  if (i < 0) r.fail(key, "a gesture (" + joined(v.gestures()) + ")");
  return i;
}

int action_index(JsonReader& r, const char* key, const pil::Vocabulary& v) {
  const std::string a = r.string(key, "");
  const int i = v.find_action(a);
  if (i < 0) r.fail(key, "an action (" + joined(v.actions()) + ")");
  return i;
}

Expect parse_expect(JsonReader r, const pil::Vocabulary& v) {
  Expect e;
  if (r.has("all_legs_delivered")) e.all_legs_delivered = r.boolean("all_legs_delivered", true);
  if (r.has("all_legs_accounted")) e.all_legs_accounted = r.boolean("all_legs_accounted", true);
  if (r.has("metrics")) {
    JsonReader m = r.object("metrics");
    std::vector<std::string> names = metric_names();
    names.insert(names.end(), world_metric_names().begin(), world_metric_names().end());
    for (const auto& name : names) {
      if (!m.has(name.c_str())) {
        m.raw(name.c_str());
        continue;
      }
      JsonReader b = m.object(name.c_str());
      Expect::Bound bound{name, std::nullopt, std::nullopt};
      if (b.has("min")) bound.min = b.number("min", 0);
      if (b.has("max")) bound.max = b.number("max", 0);
      b.finish();
      if (!bound.min && !bound.max) b.fail_here("{\"min\": x} and/or {\"max\": y}");
      if (bound.min && bound.max && *bound.min > *bound.max)
        b.fail("min", "a bound at most max (" + excerpt(*bound.max) + ")");
      e.metrics.push_back(bound);
    }
    m.finish();
  }
  auto list = [&](const char* key, auto each) {
    const nlohmann::json& arr = r.raw(key);
    if (!r.has(key)) return;
    if (!arr.is_array()) r.fail(key, "an array of objects");
    for (size_t i = 0; i < arr.size(); ++i) {
      JsonReader item(arr[i], r.file(), r.path_of(key) + "/" + std::to_string(i));
      each(item);
      item.finish();
    }
  };
  list("learnt", [&](JsonReader& it) {
    e.learnt.push_back({gesture_index(it, "gesture", v), action_index(it, "action", v),
                        it.integer("by_step", 1000000, 1, 1000000)});
  });
  auto need_step = [](JsonReader& it) {
    if (!it.has("step")) it.fail("step", "an integer step >= 1");
  };
  list("predictions", [&](JsonReader& it) {
    need_step(it);
    e.predictions.push_back({it.integer("step", 0, 1, 1000000), gesture_index(it, "gesture", v)});
  });
  list("rows", [&](JsonReader& it) {
    need_step(it);
    Expect::Row row{it.integer("step", 0, 1, 1000000), action_index(it, "action", v), {}};
    if (it.has("feedback")) {
      const std::string f = it.string("feedback", "");
      if (f != "ok" && f != "not_ok") it.fail("feedback", "\"ok\" or \"not_ok\"");
      row.ok = f == "ok";
    }
    e.rows.push_back(row);
  });
  r.finish();
  return e;
}

}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> k = {"gestures",
                                             "instruction_gestures",
                                             "feedback_gestures",
                                             "robot_actions",
                                             "manipulations",
                                             "action_gazes",
                                             "face_gazes",
                                             "ie_s",
                                             "nt_s",
                                             "rad",
                                             "legs_total",
                                             "legs_delivered",
                                             "steps",
                                             "predictions_used",
                                             "predictions_rejected",
                                             "corrections",
                                             "misdetections",
                                             "discarded",
                                             "unseen_gestures",
                                             "early_gestures",
                                             "legs_lost"};
  return k;
}

const std::vector<std::string>& world_metric_names() {
  static const std::vector<std::string> k = {
      "handovers_failed", "placements_failed",    "legs_dropped",        "legs_regrasped",
      "legs_knocked",     "palms_moved_away",     "plan_searches",       "plan_failures",
      "plan_queries",     "contacts_robot_table", "contacts_robot_user", "motions_blocked",
      "grip_slips",       "user_drops",           "max_external_torque_share",
      "contacts_robot_self"};
  return k;
}

// the scene block: obstacles on the work surface of the physical scene
static std::vector<sim::Obstacle> parse_obstacles(JsonReader sr) {
  std::vector<sim::Obstacle> out;
  const nlohmann::json& list = sr.raw("obstacles");
  if (sr.has("obstacles")) {
    if (!list.is_array()) sr.fail("obstacles", "a list of obstacles");
    if (list.size() > 64) sr.fail("obstacles", "at most 64 obstacles");
    for (size_t k = 0; k < list.size(); ++k) {
      const std::string path = sr.path_of("obstacles") + "/" + std::to_string(k);
      if (!list[k].is_object()) JsonReader(list[k], sr.file(), path).fail_here("an obstacle object");
      JsonReader o(list[k], sr.file(), path);
      sim::Obstacle ob;
      ob.name = o.string("name", "obstacle" + std::to_string(k));
      const std::string shape = o.string("shape", "box");
      if (shape != "box" && shape != "cylinder") o.fail("shape", "box or cylinder");
      ob.shape = shape == "box" ? sim::Obstacle::Shape::box : sim::Obstacle::Shape::cylinder;
      auto vec = [&](const char* key, bool positive, double lo, double hi) {
        if (!o.has(key)) o.fail(key, "[x, y, z] in metres (required)");
        const std::vector<double> v = o.numbers(key, {});
        if (v.size() != 3) o.fail(key, "[x, y, z] in metres");
        for (double x : v)
          if (!(x >= lo && x <= hi) || (positive && !(x > 0.0)))
            o.fail(key, "[x, y, z] in metres, each within [" + std::to_string(lo).substr(0, 4) +
                            ", " + std::to_string(hi).substr(0, 4) + "]" +
                            (positive ? ", above 0" : ""));
        return Eigen::Vector3d(v[0], v[1], v[2]);
      };
      ob.size = vec("size", true, 0.0, 2.0);
      ob.position = vec("position", false, -3.0, 3.0);
      ob.yaw_rad = o.ranged("yaw_deg", 0.0, -360.0, 360.0, "degrees in [-360, 360]") * M_PI / 180.0;
      if (o.boolean("lying", false)) ob.axis = Eigen::Vector3d::UnitX();
      ob.user = o.boolean("user", false);
      o.finish();
      out.push_back(ob);
    }
  }
  sr.finish();
  return out;
}

Scenario parse_scenario(const nlohmann::json& j, const std::string& file) {
  Scenario sc;
  sc.file = file;
  JsonReader r(j, file, "");
  sc.name = r.string("name", std::filesystem::path(file).stem().string());
  sc.description = r.string("description", "");
  const nlohmann::json& seed = r.raw("seed");
  if (r.has("seed")) {
    if (!seed.is_number_unsigned()) r.fail("seed", "a non-negative integer");
    sc.seed = seed.get<std::uint64_t>();
  }
  sc.method = r.string("method", sc.method);
  if (!canonical_method(sc.method)) r.fail("method", kMethodForms);
  sc.world = r.string("world", sc.world);
  if (sc.world != "symbolic" && sc.world != "physical") r.fail("world", "symbolic or physical");
  sc.perception = r.string("perception", sc.perception);
  if (sc.perception != "oracle" && sc.perception != "camera")
    r.fail("perception", "oracle or camera");

  JsonReader t = r.object("task");
  sc.layout.tables = t.integer("tables", sc.layout.tables, 1, 1000);
  sc.layout.legs_per_table = t.integer("legs_per_table", sc.layout.legs_per_table, 1, 64);
  sc.layout.locations = t.integer("locations", sc.layout.locations, 1, 64);
  t.finish();

  sc.vocab = parse_vocabulary(r);
  sc.user = parse_user(r.object("user"), sc.vocab);
  sc.detector = parse_detector(r.object("detector"));

  JsonReader tm = r.object("timing");
  sc.timing.gaze_s = tm.seconds("gaze_s", sc.timing.gaze_s);
  sc.timing.hand_s = tm.seconds("hand_s", sc.timing.hand_s);
  sc.timing.arm_s = tm.seconds("arm_s", sc.timing.arm_s);
  sc.timing.plan_s = tm.seconds("plan_s", sc.timing.plan_s);
  tm.finish();

  JsonReader pr = r.object("protocol");
  sc.protocol.ready_window_s = pr.seconds("ready_window_s", sc.protocol.ready_window_s);
  sc.protocol.feedback_window_s = pr.seconds("feedback_window_s", sc.protocol.feedback_window_s);
  // default: on with the camera perception (it has to see the thumb), off otherwise
  sc.face_for_feedback = pr.has("face_for_feedback")
                          ? std::optional<bool>(pr.boolean("face_for_feedback", false))
                          : std::nullopt;
  sc.protocol.max_rows = pr.integer("max_rows", sc.protocol.max_rows, 1, 10000000);
  sc.protocol.max_repeats = pr.integer("max_repeats", sc.protocol.max_repeats, 1, 1000);
  pr.finish();

  JsonReader ph = r.object("physics");
  sc.physics.rate_hz = ph.number("rate_hz", sc.physics.rate_hz);
  if (!(sc.physics.rate_hz >= 60.0 && sc.physics.rate_hz <= 2000.0))
    ph.fail("rate_hz", "a step rate in [60, 2000] Hz");
  sc.physics.solver_iterations =
      ph.integer("solver_iterations", sc.physics.solver_iterations, 1, 1000);
  sc.physics.speed_scale = ph.number("speed_scale", sc.physics.speed_scale);
  if (!(sc.physics.speed_scale > 0.0 && sc.physics.speed_scale <= 1.0))
    ph.fail("speed_scale", "a share of the speed limits in (0, 1]");
  sc.physics.planner = ph.string("planner", sc.physics.planner);
  if (!plan::ArmPlanner::known_planner(sc.physics.planner))
    ph.fail("planner", "rrt_connect, rrt or kpiece");
  sc.physics.plan_time_s = ph.number("plan_time_s", sc.physics.plan_time_s);
  if (!(sc.physics.plan_time_s > 0.0 && sc.physics.plan_time_s <= 60.0))
    ph.fail("plan_time_s", "a time budget in (0, 60] seconds");
  sc.physics.user_margin_m = ph.number("user_margin_m", sc.physics.user_margin_m);
  if (!(sc.physics.user_margin_m >= 0.0 && sc.physics.user_margin_m <= 0.1))
    ph.fail("user_margin_m", "a distance in [0, 0.1] m");
  sc.physics.collision_torque_share =
      ph.ranged("collision_torque_share", sc.physics.collision_torque_share, 0.0, 1.0,
                "a share of a joint's rated torque in [0, 1]");
  ph.finish();

  JsonReader fa = r.object("faults");
  auto scale = [&](const char* key, double v) {
    v = fa.number(key, v);
    if (!(v > 0.0 && v <= 10.0)) fa.fail(key, "a scale in (0, 10]");
    return v;
  };
  sc.faults.grasp_strength_scale = scale("grasp_strength_scale", sc.faults.grasp_strength_scale);
  sc.faults.friction_scale = scale("friction_scale", sc.faults.friction_scale);
  sc.faults.palm_away_prob = fa.probability("palm_away_prob", sc.faults.palm_away_prob);
  sc.faults.palm_away_m =
      fa.ranged("palm_away_m", sc.faults.palm_away_m, 0.0, 0.5, "a distance in [0, 0.5] m");
  sc.faults.handover_error_m = fa.ranged("handover_error_m", sc.faults.handover_error_m, 0.0, 0.5,
                                         "a distance in [0, 0.5] m");
  sc.faults.knock_over_prob = fa.probability("knock_over_prob", sc.faults.knock_over_prob);
  fa.finish();

  sc.obstacles = parse_obstacles(r.object("scene"));

  JsonReader cam = r.object("camera");
  sc.camera.width = cam.integer("width", sc.camera.width, 16, 4096);
  sc.camera.height = cam.integer("height", sc.camera.height, 16, 4096);
  sc.camera.hfov_deg = cam.number("hfov_deg", sc.camera.hfov_deg);
  if (!(sc.camera.hfov_deg >= 20.0 && sc.camera.hfov_deg <= 150.0))
    cam.fail("hfov_deg", "a horizontal field of view in [20, 150] degrees");
  sc.camera.threshold = cam.number("threshold", sc.camera.threshold);
  if (!(sc.camera.threshold > 0.0 && sc.camera.threshold < 1.0))
    cam.fail("threshold", "a confidence in (0, 1)");
  sc.camera.pointing_threshold = cam.number("pointing_threshold", sc.camera.pointing_threshold);
  if (!(sc.camera.pointing_threshold > 0.0 && sc.camera.pointing_threshold < 1.0))
    cam.fail("pointing_threshold", "a confidence in (0, 1)");
  sc.camera.model = cam.string("model", "");
  if (!sc.camera.model.empty() && std::filesystem::path(sc.camera.model).is_relative())
    sc.camera.model =
        (std::filesystem::path(file).parent_path() / sc.camera.model).lexically_normal().string();
  {
    JsonReader sn = cam.object("sensor");
    perception::SensorSpec& ss = sc.camera.sensor;
    ss.noise_scale = sn.ranged("noise_scale", ss.noise_scale, 0, 10, "a scale in [0, 10]");
    ss.min_range_m = sn.ranged("min_range_m", ss.min_range_m, 0, 5, "a range in [0, 5] metres");
    ss.max_range_m = sn.ranged("max_range_m", ss.max_range_m, 0.1, 20, "a range in [0.1, 20] metres");
    if (!(ss.min_range_m < ss.max_range_m)) sn.fail("min_range_m", "a range below max_range_m");
    ss.axial_a_mm = sn.ranged("axial_a_mm", ss.axial_a_mm, 0, 100, "millimetres in [0, 100]");
    ss.axial_b_mm = sn.ranged("axial_b_mm", ss.axial_b_mm, 0, 100, "mm per m^2 in [0, 100]");
    ss.axial_z0_m = sn.ranged("axial_z0_m", ss.axial_z0_m, 0, 5, "a depth in [0, 5] metres");
    ss.edge_step_m = sn.ranged("edge_step_m", ss.edge_step_m, 0.001, 1, "metres in [0.001, 1]");
    ss.lateral_px = sn.ranged("lateral_px", ss.lateral_px, 0, 10, "pixels in [0, 10]");
    ss.edge_dropout = sn.probability("edge_dropout", ss.edge_dropout);
    ss.dropout = sn.probability("dropout", ss.dropout);
    ss.quantization_mm =
        sn.ranged("quantization_mm", ss.quantization_mm, 0, 100, "millimetres in [0, 100]");
    ss.read_noise = sn.ranged("read_noise", ss.read_noise, 0, 50, "levels in [0, 50]");
    ss.shot_noise = sn.ranged("shot_noise", ss.shot_noise, 0, 5, "a variance per level in [0, 5]");
    ss.exposure_target =
        sn.ranged("exposure_target", ss.exposure_target, 0.01, 1, "a share in [0.01, 1]");
    ss.max_gain = sn.ranged("max_gain", ss.max_gain, 1, 64, "a gain in [1, 64]");
    ss.exposure_sd = sn.ranged("exposure_sd", ss.exposure_sd, 0, 1, "a std dev in [0, 1]");
    ss.white_balance_sd =
        sn.ranged("white_balance_sd", ss.white_balance_sd, 0, 0.5, "a std dev in [0, 0.5]");
    ss.exposure_time_s =
        sn.ranged("exposure_time_s", ss.exposure_time_s, 0, 0.2, "seconds in [0, 0.2]");
    sn.finish();
  }
  cam.finish();

  JsonReader sw = r.object("sweep");
  sc.sweep.methods = sw.strings("methods", pil::paper_methods());
  if (sc.sweep.methods.empty()) sw.fail("methods", std::string("at least one of ") + kMethodForms);
  for (const auto& m : sc.sweep.methods)
    if (!canonical_method(m)) sw.fail("methods", std::string("method names: ") + kMethodForms);
  sc.sweep.rates = sw.numbers("rates", sc.sweep.rates);
  if (sc.sweep.rates.empty()) sw.fail("rates", "at least one detection rate in [0, 1]");
  for (double d : sc.sweep.rates)
    if (!(d >= 0.0 && d <= 1.0)) sw.fail("rates", "detection rates in [0, 1]");
  sc.sweep.noise_scales = sw.numbers("noise_scales", {});
  for (double x : sc.sweep.noise_scales)
    if (!(x >= 0.0 && x <= 100.0)) sw.fail("noise_scales", "noise scales in [0, 100]");
  sc.sweep.reps = sw.integer("reps", sc.sweep.reps, 1, 100000);
  sw.finish();

  if (r.has("study")) sc.study = parse_study(r.object("study"));

  sc.learnt_file = r.string("learnt", "");
  if (!sc.learnt_file.empty() && std::filesystem::path(sc.learnt_file).is_relative())
    sc.learnt_file =
        (std::filesystem::path(file).parent_path() / sc.learnt_file).lexically_normal().string();

  sc.expect = parse_expect(r.object("expect"), sc.vocab.vocab());
  r.finish();
  return sc;
}

Scenario load_scenario(const std::string& file) {
  return parse_scenario(load_json_file(file), file);
}

}  // namespace app
