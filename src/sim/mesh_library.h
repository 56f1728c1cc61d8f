// Meshes for collision: loaded once through assimp, as vertex clouds and Bullet convex hulls.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

class btConvexHullShape;

namespace sim {

// a missing or unreadable mesh: the message names the file
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MeshLibrary {
 public:
  // `root`: the folder that package://pilsim/ and relative names resolve against
  explicit MeshLibrary(std::string root);
  ~MeshLibrary();

  // the file a URDF-style name refers to
  std::string resolve(const std::string& name) const;
  // every vertex of the file's meshes, in the file's frame (node transforms applied)
  const std::vector<Eigen::Vector3d>& vertices(const std::string& name);
  // a convex hull of the vertices, scaled; owned by the library
  btConvexHullShape* hull(const std::string& name, const Eigen::Vector3d& scale);

 private:
  std::string root_;
  std::map<std::string, std::vector<Eigen::Vector3d>> vertices_;
  std::vector<std::unique_ptr<btConvexHullShape>> hulls_;
  std::map<std::string, btConvexHullShape*> hull_by_key_;
};

}  // namespace sim
