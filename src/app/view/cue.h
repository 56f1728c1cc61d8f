// Gaze cues made visible (issue 7): where the head's eyes are, what the current gaze looks
// at, the caption that names the gaze and the action it announces, and the marker bodies (a
// ray from the eyes to the target, a ring about the target, the target leg lit up) that the
// viewer and the demo add to the scene. Computed from the public state of the physical world
// and the task, the same targets PhysicalWorld::gaze aims the head at.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "sim/sim_world.h"
#include "task/table_assembly.h"

namespace app::view {

struct Cue {
  bool valid = false;
  int gaze = -1;                     // e, an index of the vocabulary's gazes
  std::string gaze_name;             // hand, object, palm, position, face
  int action = -1;                   // the action it announces (-1: the face gaze)
  std::string action_name;
  bool after_action_gaze = false;    // a face gaze that follows an action gaze (alternating)
  int leg = -1;                      // the leg looked at (object gaze), else -1
  Eigen::Vector3d eyes = Eigen::Vector3d::Zero();    // between the head's eye cameras
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // what the gaze aims at
  std::string caption;               // "object gaze: announces 'object' (...)"
};

// targets the world knows better than the scene's nominal points: where the next handover
// happens (PhysicalWorld::handover_point, the palm the camera saw) and where the ready gaze
// looks (PhysicalOptions::ready_gaze_target)
struct CueTargets {
  std::optional<Eigen::Vector3d> palm, face;
};

// the cue for gaze e with the world as it is now; `announced` is the action whose gaze e is
// (-1 for the face gaze); `after_action`: a face gaze right after an action gaze
Cue make_cue(const sim::SimWorld& sim, const task::TableAssembly& task, int e, int announced,
             bool after_action, const CueTargets& targets = {});

// what an action does, in a few words, for captions ("reach the pointed leg")
std::string action_words(const std::string& action);

// the colour of a gaze's markers (sRGB)
Eigen::Vector3d cue_colour(const std::string& gaze_name);

// the marker bodies of a cue (empty when it is not valid); legs named "leg<i>" in `bodies`
// are lit up in place when the cue looks at them
std::vector<render::Body> cue_bodies(const Cue& cue);
void highlight_target(const Cue& cue, std::vector<render::Body>& bodies);

}  // namespace app::view
