// The table-assembly scene: the work table, the small table top being assembled, its legs,
// and the user across the table (a mannequin and a hand whose phalanges the renderer scales).
#include <numbers>

#include "catalogue.h"

namespace mesh_gen {

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Affine3d shift(double x, double y, double z) {
  return Eigen::Affine3d(Eigen::Translation3d(x, y, z));
}

Material skin() { return {"skin", {0.87, 0.68, 0.55}, 0.7}; }
Material shirt() { return {"shirt", {0.25, 0.40, 0.65}, 0.8}; }
Material trousers() { return {"trousers", {0.18, 0.19, 0.24}, 0.8}; }

// a capsule along +z whose end radii differ: spheres r0 about z = 0 and r1 about z = len
TriMesh tapered_capsule(double r0, double r1, double len, int segments) {
  const int steps = 3;
  Profile p;
  p.arc(0.0, 0.0, r0, -0.5 * kPi, 0.0, steps);
  p.line_to(r1, len);
  p.arc(0.0, len, r1, 0.0, 0.5 * kPi, steps);
  return lathe(p, segments);
}

// the assembly table: a 1.2 x 0.8 top, 0.04 thick, its upper face at z = 0.75, on four legs;
// frame on the floor under the top's centre
MeshAsset table() {
  const Material top_wood{"wood_light", {0.80, 0.64, 0.44}, 0.6};
  const Material leg_wood{"wood_leg", {0.68, 0.52, 0.34}, 0.6};
  TriMesh top = transformed(rounded_box({1.2, 0.8, 0.04}, 0.004, 1), shift(0, 0, 0.73));
  TriMesh legs;
  for (double x : {-0.54, 0.54}) {
    for (double y : {-0.34, 0.34}) {
      legs.append(transformed(rounded_box({0.05, 0.05, 0.71}, 0.0, 0), shift(x, y, 0.355)));
    }
  }
  return {"table", {{"top", top_wood, top}, {"legs", leg_wood, legs}}};
}

// the small table top being assembled, 0.5 x 0.5 x 0.03 about its centre, with four leg
// sockets (rings of radius 0.025, 0.02 deep) hanging under it at (+-0.2, +-0.2)
MeshAsset table_top() {
  const Material wood{"wood_top", {0.86, 0.72, 0.52}, 0.55};
  const Material socket{"socket_dark", {0.36, 0.26, 0.17}, 0.6};
  TriMesh sockets;
  for (double x : {-0.2, 0.2}) {
    for (double y : {-0.2, 0.2}) {
      // the ring, and the dark floor of the hole seen from below
      TriMesh s = hanging_ring(0.02, 0.025, -0.035, -0.015, 16);
      s.append(disc(0.02, -0.0152, false, 16));
      sockets.append(transformed(s, shift(x, y, 0)));
    }
  }
  return {"table_top",
          {{"board", wood, rounded_box({0.5, 0.5, 0.03}, 0.003, 1)}, {"sockets", socket, sockets}}};
}

// a table leg: radius 0.02, 0.4 long from z = 0 up
MeshAsset leg() {
  const Material wood{"wood_top", {0.86, 0.72, 0.52}, 0.55};
  return {"leg", {{"leg", wood, rounded_cylinder(0.02, 0.0, 0.4, 0.002, 16, 1)}}};
}

// the mannequin's torso, facing +x: frame at the waist centre; chest up to z = 0.55,
// shoulders at (0, +-0.2, 0.5), hips and legs down to z = -1.0 (the floor when standing)
MeshAsset mannequin_torso() {
  TriMesh chest = transformed(rounded_box({0.22, 0.38, 0.55}, 0.06, 2), shift(0, 0, 0.275));
  TriMesh hips = transformed(rounded_box({0.2, 0.34, 0.22}, 0.05, 1), shift(0, 0, -0.09));
  for (double y : {-0.09, 0.09}) {
    hips.append(transformed(tapered_capsule(0.055, 0.075, 0.72, 12), shift(0, y, -0.945)));
  }
  return {"mannequin_torso", {{"shirt", shirt(), chest}, {"trousers", trousers(), hips}}};
}

// the mannequin's head, facing +x: frame at the neck's base (the torso's top), the skull an
// ellipsoid about z = 0.17 with hair over the top and back and a nose in front
MeshAsset mannequin_head() {
  const Material hair{"hair", {0.24, 0.16, 0.10}, 0.9};
  const Eigen::Vector3d radii(0.095, 0.078, 0.115);
  TriMesh head = rounded_cylinder(0.05, -0.02, 0.1, 0.0, 16);
  head.append(transformed(sphere(1.0, 20), shift(0, 0, 0.17) * Eigen::Scaling(radii)));
  head.append(
      transformed(sphere(1.0, 8), shift(0.093, 0, 0.16) * Eigen::Scaling(0.018, 0.012, 0.022)));
  // the upper half of a slightly larger ellipsoid, tilted back 20 degrees, closed below
  Profile cap;
  cap.point(0.0, 0.0, 0.0, -1.0).point(1.0, 0.0, 0.0, -1.0);
  cap.arc(0.0, 0.0, 1.0, 0.0, 0.5 * kPi, 4);
  const Eigen::Affine3d X = shift(-0.004, 0, 0.175) *
                            Eigen::Scaling(radii + Eigen::Vector3d::Constant(0.004)) *
                            Eigen::AngleAxisd(-20.0 * kPi / 180.0, Eigen::Vector3d::UnitY());
  return {"mannequin_head",
          {{"skin", skin(), head}, {"hair", hair, transformed(lathe(cap, 20), X)}}};
}

// an arm bone along -z from its joint at the origin, spheres on both joints
TriMesh arm_bone(double r_top, double r_bottom, double len) {
  const Eigen::Affine3d flip(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  return transformed(tapered_capsule(r_top, r_bottom, len, 16), flip);
}

// the upper arm: shoulder at the origin, elbow at z = -0.3, in a sleeve
MeshAsset mannequin_upper_arm() {
  return {"mannequin_upper_arm", {{"sleeve", shirt(), arm_bone(0.048, 0.042, 0.3)}}};
}

// the forearm: elbow at the origin, wrist at z = -0.27
MeshAsset mannequin_forearm() {
  return {"mannequin_forearm", {{"skin", skin(), arm_bone(0.040, 0.027, 0.27)}}};
}

// the palm: frame at the wrist, fingers along +x, 0.09 long, 0.085 wide (y), 0.025 thick (z)
// (the user's hand in the physics: its convex hull, and the resting hand in the snapshot)
MeshAsset hand_palm() {
  TriMesh palm = transformed(rounded_box({0.09, 0.085, 0.025}, 0.008, 2), shift(0.045, 0, 0));
  return {"hand_palm", {{"palm", skin(), palm}}};
}

// the palm a gesture is drawn with (sim::hand_bodies; the physics keeps hand_palm): 0.094 long
// (to just past the knuckles, so the fingers join it), 0.085 wide (y), 0.026 thick (z), its
// edges rounded to almost half its thickness (a pad, not a box: it reads as a palm at 640x480)
MeshAsset hand_palm_round() {
  TriMesh palm = transformed(rounded_box({0.094, 0.085, 0.026}, 0.012, 4), shift(0.047, 0, 0));
  return {"hand_palm_round", {{"palm", skin(), palm}}};
}

// a unit phalanx: a capsule of radius 0.08 whose end spheres sit on x = 0 and x = 1; the
// renderer scales x by the bone's length and y, z by its radius / 0.08
MeshAsset hand_phalanx() {
  const Eigen::Affine3d z_to_x(Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitY()));
  return {"hand_phalanx", {{"bone", skin(), transformed(capsule(0.08, 0.0, 1.0, 12), z_to_x)}}};
}

}  // namespace

std::vector<MeshAsset> scene_meshes() {
  std::vector<MeshAsset> v;
  v.push_back(table());
  v.push_back(table_top());
  v.push_back(leg());
  v.push_back(mannequin_torso());
  v.push_back(mannequin_head());
  v.push_back(mannequin_upper_arm());
  v.push_back(mannequin_forearm());
  v.push_back(hand_palm());
  v.push_back(hand_palm_round());
  v.push_back(hand_phalanx());
  return v;
}

}  // namespace mesh_gen
