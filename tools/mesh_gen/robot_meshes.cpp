// Robin's meshes: the KUKA LWR 4+ (robin-facts.md: joint origins 0.11, 0.2005, 0.20, 0.20,
// 0.20, 0.19, 0.078 m along z; axes +z, -y, +z, +y, +z, -y, +z), the Schunk SDH-2, the KIT
// head and the torso. Our own shapes, not copies of the vendors' meshes.
#include <cmath>
#include <numbers>
#include <string>

#include "catalogue.h"

namespace mesh_gen {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kArmSegments = 20;   // around the arm's links
constexpr int kRingSegments = 16;  // around the joints' rings and covers
constexpr int kHandSegments = 12;  // around the hand's small parts
constexpr int kQuarter = 4;        // arc steps per quarter circle on the arm

Material kuka_orange() { return {"kuka_orange", {1.0, 0.42, 0.0}, 0.45}; }
Material joint_grey() { return {"joint_grey", {0.52, 0.53, 0.55}, 0.5}; }
Material base_grey() { return {"base_grey", {0.60, 0.60, 0.62}, 0.55}; }
Material flange_metal() { return {"flange_metal", {0.35, 0.35, 0.37}, 0.35, 0.8}; }

// an affine map that turns +z into +x (a rotation of +90 deg about y)
Eigen::Affine3d z_to_x() {
  return Eigen::Affine3d(Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitY()));
}
// an affine map that turns +z into +y (a rotation of -90 deg about x)
Eigen::Affine3d z_to_y() {
  return Eigen::Affine3d(Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitX()));
}
Eigen::Affine3d shift(double x, double y, double z) {
  return Eigen::Affine3d(Eigen::Translation3d(x, y, z));
}

// how one end of an arm link is shaped
struct LinkEnd {
  double r;    // m
  bool round;  // a hemisphere centred on the joint (pitch joints) or flat (roll joints)
};

// the orange shell of an LWR link from z = 0 to z = z_top: a hemisphere about a pitch joint so
// the shape stays whole when the joint turns, a flat face with a small fillet at a roll joint
TriMesh lwr_shell(LinkEnd bottom, LinkEnd top, double z_top) {
  const double fillet = 0.004;
  Profile p;
  // bottom end
  if (bottom.round) {
    p.arc(0.0, 0.0, bottom.r, -0.5 * kPi, 0.0, kQuarter);
  } else {
    p.point(0.0, 0.0, 0.0, -1.0).point(bottom.r - fillet, 0.0, 0.0, -1.0);
    p.arc(bottom.r - fillet, fillet, fillet, -0.5 * kPi, 0.0, 2);
  }
  // side (a slight taper towards the wrist) and top end
  if (top.round) {
    p.line_to(top.r, z_top);
    p.arc(0.0, z_top, top.r, 0.0, 0.5 * kPi, kQuarter);
  } else {
    p.line_to(top.r, z_top - fillet);
    p.arc(top.r - fillet, z_top - fillet, fillet, 0.0, 0.5 * kPi, 2);
    p.point(0.0, z_top, 0.0, 1.0);
  }
  return lathe(p, kArmSegments);
}

// the grey ring that marks a roll joint: a short band just above the seam at z = 0
TriMesh roll_ring(double r) {
  return rounded_cylinder(r + 0.004, -0.006, 0.012, 0.002, kRingSegments, 1);
}

// the grey covers that mark a pitch joint: two discs on the joint's axis (y), each side
TriMesh pitch_covers(double r) {
  const double rc = 0.6 * r;                                 // cover radius
  const double inside = std::sqrt(r * r - rc * rc) - 0.004;  // starts inside the sphere
  TriMesh m = transformed(rounded_cylinder(rc, inside, r + 0.004, 0.0, kRingSegments), z_to_y());
  m.append(transformed(rounded_cylinder(rc, -(r + 0.004), -inside, 0.0, kRingSegments), z_to_y()));
  return m;
}

MeshAsset lwr_base() {
  return {"lwr_base",
          {{"housing", base_grey(), rounded_cylinder(0.07, 0.0, 0.11, 0.004, kArmSegments, 1)}}};
}

// link i (1..6) in the frame of joint i; its length is the distance to joint i + 1
MeshAsset lwr_link(int i) {
  // joint radii taper from 0.07 m at the shoulder to 0.055 m at the wrist
  static constexpr double kLength[6] = {0.2005, 0.20, 0.20, 0.20, 0.19, 0.078};
  static constexpr double kRadius[7] = {0.070, 0.070, 0.066, 0.066, 0.061, 0.061, 0.055};
  // joints 2, 4, 6 pitch (about y): the links meeting there end in hemispheres about them
  const bool pitch_below = (i % 2) == 0;
  const double len = kLength[i - 1];
  // at a pitch joint this link's hemisphere is 0.8 mm smaller than the one of the link below,
  // so the two never fight for the same pixels
  const LinkEnd bottom{pitch_below ? kRadius[i - 1] - 0.0008 : kRadius[i - 1], pitch_below};
  const LinkEnd top{kRadius[i], !pitch_below};
  // link 6 stops where link 7's flange disc begins, 0.02 m below joint 7
  const double z_top = i == 6 ? len - 0.02 : len;
  MeshAsset a{"lwr_link" + std::to_string(i), {}};
  a.parts.push_back({"shell", kuka_orange(), lwr_shell(bottom, top, z_top)});
  a.parts.push_back({pitch_below ? "joint_covers" : "joint_ring", joint_grey(),
                     pitch_below ? pitch_covers(kRadius[i - 1]) : roll_ring(kRadius[i - 1])});
  return a;
}

// link 7: the flange disc, 0.02 m thick, below joint 7 so that its face is the flange frame
MeshAsset lwr_link7() {
  TriMesh disc_mesh = rounded_cylinder(0.05, -0.02, 0.0, 0.002, kArmSegments, 1);
  TriMesh ring = rounded_cylinder(0.057, -0.02, -0.012, 0.002, kRingSegments, 1);
  return {"lwr_link7", {{"flange", flange_metal(), disc_mesh}, {"joint_ring", joint_grey(), ring}}};
}

// the SDH-2 palm: a grey housing with a black top plate whose face (z = 0.0745) carries the
// three finger bases on the corners of a 66 mm equilateral triangle (circumradius 38.1 mm)
MeshAsset sdh_palm() {
  const Material housing{"sdh_grey", {0.45, 0.46, 0.48}, 0.5};
  const Material plate{"sdh_black", {0.10, 0.10, 0.11}, 0.6};
  return {"sdh_palm",
          {{"housing", housing, rounded_cylinder(0.045, 0.0, 0.064, 0.003, kArmSegments, 1)},
           {"top_plate", plate, rounded_cylinder(0.044, 0.062, 0.0745, 0.004, kArmSegments)}}};
}

// a finger joint's housing: a sphere on the joint, whatever its axis
TriMesh knuckle(double r) { return sphere(r, kHandSegments); }

// a finger's base: the knuckle housing from the palm's face up to the proximal axis, 16.5 mm
// above it (fingers 1 and 3 turn about its axis)
MeshAsset sdh_knuckle() {
  const Material joint{"sdh_dark", {0.22, 0.22, 0.24}, 0.5};
  return {"sdh_knuckle", {{"housing", joint, rounded_cylinder(0.0125, 0.0, 0.0165, 0.002,
                                                               kRingSegments, 1)}}};
}

MeshAsset sdh_proximal() {
  const Material link{"sdh_grey", {0.45, 0.46, 0.48}, 0.5};
  const Material joint{"sdh_dark", {0.22, 0.22, 0.24}, 0.5};
  const double len = 0.0865;
  TriMesh body = transformed(rounded_box({0.022, 0.020, len}, 0.004, 1), shift(0, 0, 0.5 * len));
  return {"sdh_proximal", {{"link", link, body}, {"knuckle", joint, knuckle(0.0125)}}};
}

MeshAsset sdh_distal() {
  const Material link{"sdh_dark", {0.22, 0.22, 0.24}, 0.5};
  const Material joint{"sdh_black", {0.10, 0.10, 0.11}, 0.6};
  const double len = 0.0685;
  // a large bevel rounds the tip
  TriMesh body = transformed(rounded_box({0.020, 0.018, len}, 0.0085, 1), shift(0, 0, 0.5 * len));
  return {"sdh_distal", {{"link", link, body}, {"knuckle", joint, knuckle(0.011)}}};
}

// the KIT head's neck: a flange and a column, 0.12 m tall from z = 0
MeshAsset kit_neck() {
  const Material dark{"kit_dark", {0.20, 0.20, 0.22}, 0.5};
  TriMesh m = rounded_cylinder(0.05, 0.0, 0.015, 0.003, kArmSegments, 1);
  m.append(rounded_cylinder(0.03, 0.012, 0.12, 0.004, kRingSegments));
  return {"kit_neck", {{"column", dark, m}}};
}

// the head shell, 0.15 deep (x), 0.2 wide (y), 0.16 tall (z), centred on the head frame; a
// dark band across the front face (x = 0.075) where the eyes sit
MeshAsset kit_head() {
  const Material shell{"kit_shell", {0.86, 0.86, 0.84}, 0.4};
  const Material dark{"kit_dark", {0.20, 0.20, 0.22}, 0.5};
  TriMesh band = transformed(rounded_box({0.01, 0.17, 0.06}, 0.003, 1), shift(0.072, 0, 0));
  return {"kit_head",
          {{"shell", shell, rounded_box({0.15, 0.20, 0.16}, 0.035, 3)}, {"face_band", dark, band}}};
}

// an eyeball of radius 0.02 m about its pan/tilt centre, the dark pupil (the camera's lens)
// facing +x
MeshAsset kit_eye() {
  const Material white{"eye_white", {0.95, 0.95, 0.95}, 0.3};
  const Material pupil{"eye_pupil", {0.04, 0.04, 0.05}, 0.2};
  const double r = 0.0203, half_angle = 28.0 * kPi / 180.0;
  const double rc = r * std::sin(half_angle);
  // a lens: a flat back inside the eyeball, a side wall and a spherical cap just proud of it
  Profile p;
  p.point(0.0, 0.012, 0.0, -1.0).point(rc, 0.012, 0.0, -1.0);
  p.line_to(rc, r * std::cos(half_angle));
  p.arc(0.0, 0.0, r, 0.5 * kPi - half_angle, 0.5 * kPi, 3);
  TriMesh lens = transformed(lathe(p, kArmSegments), z_to_x());
  return {"kit_eye", {{"eyeball", white, sphere(0.02, kArmSegments)}, {"pupil", pupil, lens}}};
}

// Robin's torso and pedestal: 0.35 deep (x), 0.45 wide (y), from z = 0 to 1.3
MeshAsset torso() {
  const Material dark{"torso_dark", {0.22, 0.22, 0.24}, 0.6};
  TriMesh box = transformed(rounded_box({0.35, 0.45, 1.3}, 0.02, 2), shift(0, 0, 0.65));
  return {"torso", {{"body", dark, box}}};
}

}  // namespace

std::vector<MeshAsset> robot_meshes() {
  std::vector<MeshAsset> v;
  v.push_back(lwr_base());
  for (int i = 1; i <= 6; ++i) v.push_back(lwr_link(i));
  v.push_back(lwr_link7());
  v.push_back(sdh_palm());
  v.push_back(sdh_knuckle());
  v.push_back(sdh_proximal());
  v.push_back(sdh_distal());
  v.push_back(kit_neck());
  v.push_back(kit_head());
  v.push_back(kit_eye());
  v.push_back(torso());
  return v;
}

}  // namespace mesh_gen
