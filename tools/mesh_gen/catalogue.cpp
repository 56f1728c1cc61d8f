#include "catalogue.h"

#include <set>
#include <stdexcept>
#include <utility>

namespace mesh_gen {

Material::Material(std::string name_, Eigen::Vector3d colour_, double roughness_, double metallic_)
    : name(std::move(name_)), colour(colour_), roughness(roughness_), metallic(metallic_) {
  // every channel and factor lies in [0, 1]
  const auto in_unit = [](double x) { return x >= 0.0 && x <= 1.0; };
  if (!in_unit(colour.x()) || !in_unit(colour.y()) || !in_unit(colour.z())) {
    throw std::invalid_argument("material " + name + ": colour channels must lie in [0, 1]");
  }
  if (!in_unit(roughness) || !in_unit(metallic)) {
    throw std::invalid_argument("material " + name + ": roughness, metallic must lie in [0, 1]");
  }
}

std::size_t MeshAsset::num_triangles() const {
  std::size_t n = 0;
  for (const Part& p : parts) n += p.mesh.num_triangles();
  return n;
}

std::vector<MeshAsset> all_meshes() {
  std::vector<MeshAsset> v = robot_meshes();
  std::vector<MeshAsset> scene = scene_meshes();
  v.insert(v.end(), std::make_move_iterator(scene.begin()), std::make_move_iterator(scene.end()));
  // file names must not collide, nor part names within a file
  std::set<std::string> names;
  for (const MeshAsset& a : v) {
    if (!names.insert(a.name).second) throw std::logic_error("two meshes named " + a.name);
    std::set<std::string> parts;
    for (const Part& p : a.parts) {
      if (!parts.insert(p.name).second) {
        throw std::logic_error(a.name + ": two parts named " + p.name);
      }
      if (p.mesh.num_triangles() == 0) throw std::logic_error(a.name + "/" + p.name + " is empty");
    }
  }
  return v;
}

}  // namespace mesh_gen
