// Head gaze: neck and eye angles that point the head camera (the left eye's wide-angle
// camera) at a target, and the right eye at the same target (vergence). The five gazes of
// pil-spec.md (hand, object, palm, position, face) are each a target point.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/chain.h"

namespace robot {

struct GazeResult {
  bool reached = false;
  Eigen::VectorXd q;       // the model positions with the head's dofs set
  double error_rad = 0.0;  // angle between the camera's optical axis and the target
  std::string message;
};

class HeadGaze {
 public:
  // the head chain from the root to `camera_link`, the right eye from `right_eye_pan`
  explicit HeadGaze(const RobotModel& model, const std::string& camera_link = "left_eye_camera",
                    const std::string& right_pan_joint = "right_eye_pan",
                    const std::string& right_camera_link = "right_eye_camera");

  // points the camera (optical axis +z) at p_W; tolerance 0.5 degrees
  GazeResult look_at(const Eigen::VectorXd& q_model, const Eigen::Vector3d& p_W) const;

  const Chain& chain() const { return chain_; }

 private:
  Chain chain_;
  Chain right_;
  int right_pan_dof_;
  JointLimits right_pan_limits_;
};

// the angle between a camera's optical axis (+z of X_WC) and the direction to p_W
double gaze_error(const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& p_W);

}  // namespace robot
