#include "app/view/panels.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/view/cue.h"

namespace app::view {
namespace {

const char* feedback_name(int f) { return f < 0 ? "none" : f == 0 ? "thumb_up" : "thumb_down"; }

}  // namespace

// fbw, fbh: the window in screen units (ImGui's coordinates), not framebuffer pixels
void draw_panels(const Panel& p, Session& s, Ui& ui, const ViewReport& rep, int fbw, int fbh,
                 int inset_w, int inset_h, const SeenTexture& seen) {
  const pil::Vocabulary& v = s.vocab();
  const float left_w = 390;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(left_w, 205), ImGuiCond_FirstUseEver);
  ImGui::Begin("Episode");
  if (ImGui::Button(ui.playing ? "Pause" : "Play")) ui.playing = !ui.playing;
  ImGui::SameLine();
  if (ImGui::Button("Step")) ui.step = true;
  ImGui::SameLine();
  float sp = static_cast<float>(ui.speed);
  ImGui::SetNextItemWidth(150);
  if (ImGui::SliderFloat("speed", &sp, 0.125f, 16.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    ui.speed = sp;
  ImGui::Text("phase %s, step %d%s", p.phase.c_str(), p.step,
              p.finished ? (p.completed ? ", completed" : ", stopped") : "");
  if (p.finished && !p.stop_reason.empty()) ImGui::TextWrapped("%s", p.stop_reason.c_str());
  if (!p.error.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", p.error.c_str());
  ImGui::Text("%.1f fps", rep.fps);
  ImGui::Separator();
  bool plays = s.person_plays();
  if (ImGui::Checkbox("You play the user (Tab)", &plays)) s.set_person_plays(plays);
  ImGui::Checkbox("gaze cue", &ui.show_cue);
  for (int g = 0; g < v.num_gestures(); ++g) {
    if (g) ImGui::SameLine();
    const std::string label = std::to_string(g + 1) + " " + v.gesture(g);
    if (ImGui::Button(label.c_str())) s.key_instruction(g);
  }
  if (ImGui::Button("U thumb_up")) s.key_feedback(0);
  ImGui::SameLine();
  if (ImGui::Button("D thumb_down")) s.key_feedback(1);
  ImGui::SameLine();
  if (ImGui::Button("S silent")) s.key_silence();
  ImGui::SameLine();
  if (ImGui::Button("A virtual user")) s.key_pass();
  if (!p.waiting.empty())
    ImGui::TextColored(ImVec4(1, 0.85f, 0.2f, 1), "your %s? (the virtual user: %s)",
                       p.waiting.c_str(), p.suggestion.c_str());
  const std::string pend = s.pending();
  if (!pend.empty()) ImGui::Text("keyed: %s", pend.c_str());
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(8, 220), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(left_w, 110), ImGuiCond_FirstUseEver);
  ImGui::Begin("State");
  if (p.state)
    ImGui::Text("s_t = (%s, %s, %s)", v.gesture(p.state->g).c_str(), v.action(p.state->a).c_str(),
                v.hand_state(p.state->h).c_str());
  else
    ImGui::Text("s_t: none yet");
  ImGui::Text("last prediction g_t+1: %s",
              p.prediction ? v.gesture(*p.prediction).c_str() : "none");
  ImGui::Text("the hand shows: %s", p.hand.empty() ? "nothing" : p.hand.c_str());
  ImGui::TextWrapped("%s", p.task.c_str());
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(8, 336), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(left_w, 170), ImGuiCond_FirstUseEver);
  ImGui::Begin("Candidates");
  ImGui::Text("ranked by %s", p.have_proposal ? pil::module_name(p.module) : "-");
  if (ImGui::BeginTable("cands", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("a");
    ImGui::TableSetupColumn("P(a|s)");
    ImGui::TableSetupColumn("q_a");
    ImGui::TableSetupColumn("score");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (const Candidate& c : p.candidates) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s", v.action(c.action).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", c.p);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", c.q);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", c.score);
      ImGui::TableNextColumn();
      ImGui::Text("%s", c.chosen ? "announced" : c.rejected ? "rejected" : c.candidate ? "" : "redundant");
    }
    ImGui::EndTable();
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(8, 512), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(left_w, static_cast<float>(std::max(120, fbh - 520))),
                           ImGuiCond_FirstUseEver);
  ImGui::Begin("Table T");
  const int na = v.num_actions();
  if (ImGui::BeginTable("T", na + 1, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                         ImGuiTableFlags_ScrollY)) {
    ImGui::TableSetupColumn("s = (g, a, h)", ImGuiTableColumnFlags_WidthFixed, 150.0f);
    for (int a = 0; a < na; ++a) ImGui::TableSetupColumn(v.action(a).c_str());
    ImGui::TableHeadersRow();
    std::map<std::tuple<int, int, int>, std::vector<std::pair<long long, long long>>> rows;
    for (const auto& c : p.table) {
      auto& r = rows[{c.g, c.a, c.h}];
      r.resize(na, {0, 0});
      r[c.a_next] = {c.count, c.ok};
    }
    for (const auto& [k, r] : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s, %s, %s", v.gesture(std::get<0>(k)).c_str(), v.action(std::get<1>(k)).c_str(),
                  v.hand_state(std::get<2>(k)).c_str());
      for (int a = 0; a < na; ++a) {
        ImGui::TableNextColumn();
        if (r[a].first) {
          if (r[a].second)
            ImGui::Text("%lld (%lld ok)", r[a].first, r[a].second);
          else
            ImGui::Text("%lld", r[a].first);
        }
      }
    }
    ImGui::EndTable();
  }
  ImGui::End();

  const float right_w = 420;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fbw) - right_w - 8,
                                 static_cast<float>(inset_h) + 40),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(right_w, 150), ImGuiCond_FirstUseEver);
  ImGui::Begin("Counters");
  const loop::Counters& c = p.counters;
  ImGui::Text("user gestures %d (instruction %d, feedback %d)", c.gestures(),
              c.instruction_gestures, c.feedback_gestures);
  ImGui::Text("robot actions %d (manipulations %d, action gazes %d, face gazes %d)",
              c.robot_actions(), c.manipulations, c.action_gazes, c.face_gazes);
  ImGui::Text("predictions used %d, rejected %d", c.predictions_used, c.predictions_rejected);
  ImGui::Text("corrections %d, misdetections %d, discarded %d", c.corrections, c.misdetections,
              c.discarded);
  ImGui::Text("legs %d/%d delivered, %d lost", c.legs_delivered, c.legs_total, c.legs_lost);
  ImGui::Text("IE %.1f s, NT %.1f s, RAD %.3f", c.ie_s, c.nt_s, c.rad());
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fbw) - right_w - 8,
                                 static_cast<float>(inset_h) + 196),
                          ImGuiCond_FirstUseEver);
  const bool camera = p.perception == "camera";
  ImGui::SetNextWindowSize(ImVec2(right_w, camera ? 150.0f : 230.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("Trace");
  if (ImGui::BeginTable("trace", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                        ImGuiTableFlags_ScrollY)) {
    for (const char* h : {"t", "g_t", "e", "f", "a_next", "note"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (auto it = p.recent.rbegin(); it != p.recent.rend(); ++it) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", it->t);
      ImGui::TableNextColumn();
      ImGui::Text("%s", v.gesture(it->s.g).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s", v.gaze(it->gaze).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s", it->ok ? "ok" : "not_ok");
      ImGui::TableNextColumn();
      ImGui::Text("%s", v.action(it->action).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s (%s)", it->note.c_str(), feedback_name(it->shown_feedback));
    }
    ImGui::EndTable();
  }
  ImGui::End();

  // the camera perception: what the detector saw for the last sign shown
  if (camera) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fbw) - right_w - 8,
                                   static_cast<float>(inset_h) + 352),
                            ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(right_w, 148), ImGuiCond_FirstUseEver);
    ImGui::Begin("Detector");
    const Seen& d = p.seen;
    if (d.views == 0) {
      ImGui::Text("no sign shown to the head camera yet");
    } else {
      ImGui::BeginGroup();
      ImGui::Text("view %d, shown: %s%s", d.views, d.shown.c_str(),
                  d.in_view ? "" : " (partly out of view)");
      const ImVec4 col = d.detected == d.shown ? ImVec4(0.4f, 1, 0.4f, 1)
                         : d.detected == "discard" || d.detected == "no hand"
                             ? ImVec4(1, 0.85f, 0.2f, 1)
                             : ImVec4(1, 0.4f, 0.4f, 1);
      ImGui::TextColored(col, "detected: %s", d.detected.c_str());
      ImGui::Text("confidence %.2f", d.confidence);
      if (!d.best.empty() && d.best != d.detected) ImGui::Text("best class: %s", d.best.c_str());
      ImGui::TextWrapped("the loop got: %s", d.taken.empty() ? "-" : d.taken.c_str());
      ImGui::Checkbox("in the inset", &ui.detector_inset);
      ImGui::EndGroup();
      if (seen.tex) {
        ImGui::SameLine();
        const float w = 136, h = w * static_cast<float>(seen.height) / static_cast<float>(std::max(1, seen.width));
        ImGui::Image(seen.id(), ImVec2(w, h));
      }
    }
    ImGui::End();
  }

  // the detector's frame in the inset's place
  const bool seen_inset = ui.detector_inset && seen.tex;
  if (seen_inset)
    ImGui::GetBackgroundDrawList()->AddImage(
        seen.id(), ImVec2(static_cast<float>(fbw - inset_w - 8), 8.0f),
        ImVec2(static_cast<float>(fbw - 8), static_cast<float>(inset_h + 8)));

  // the head camera's label under the inset, and the caption at the bottom
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fbw - inset_w - 8), static_cast<float>(inset_h + 10)));
  ImGui::SetNextWindowBgAlpha(0.5f);
  ImGui::Begin("##inset", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::Text(seen_inset ? "what the detector saw (head camera, left eye)"
                         : "head camera (left eye)");
  ImGui::End();
  if (p.cue.valid) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fbw) * 0.5f + 0.5f * left_w,
                                   static_cast<float>(fbh) - 16),
                            ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.65f);
    ImGui::Begin("##caption", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::SetWindowFontScale(1.5f);
    const Eigen::Vector3d col = cue_colour(p.cue.gaze_name);
    ImGui::TextColored(ImVec4(static_cast<float>(col.x()), static_cast<float>(col.y()),
                              static_cast<float>(col.z()), 1),
                       "%s", p.cue.caption.c_str());
    ImGui::End();
  }
}

}  // namespace app::view
