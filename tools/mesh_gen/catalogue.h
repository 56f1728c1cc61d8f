// The meshes pilsim ships: Robin (two KUKA LWR 4+ arms, two Schunk SDH-2 hands, the KIT
// head, a torso) and the table-assembly scene (table, table top, legs, a mannequin user
// and a hand). Each asset becomes one file assets/meshes/<name>.glb, in its own link frame,
// in metres; docs/meshes.md lists the frames.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry.h"

namespace mesh_gen {

// a surface's look; exported as base colour (and diffuse colour), roughness and metalness
struct Material {
  std::string name;
  Eigen::Vector3d colour;  // RGB in [0, 1]
  double roughness = 0.6;  // [0, 1]
  double metallic = 0.0;   // [0, 1]
  // checks the ranges; throws std::invalid_argument naming the material
  Material(std::string name, Eigen::Vector3d colour, double roughness, double metallic = 0.0);
};

// one piece of an asset with a single material
struct Part {
  std::string name;  // unique within the asset
  Material material;
  TriMesh mesh;
};

// one output file: a named node holding one or more parts, all in the asset's frame
struct MeshAsset {
  std::string name;  // file stem and node name, e.g. "lwr_link1"
  std::vector<Part> parts;

  std::size_t num_triangles() const;
};

// the robot's meshes: lwr_base, lwr_link1..7, sdh_*, kit_*, torso
std::vector<MeshAsset> robot_meshes();
// the scene's meshes: table, table_top, leg, mannequin_*, hand_*
std::vector<MeshAsset> scene_meshes();
// both lists, robot first; names are unique
std::vector<MeshAsset> all_meshes();

}  // namespace mesh_gen
