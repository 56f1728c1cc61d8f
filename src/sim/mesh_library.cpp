#include "sim/mesh_library.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <functional>

namespace sim {

MeshLibrary::MeshLibrary(std::string root) : root_(std::move(root)) {}
MeshLibrary::~MeshLibrary() = default;

std::string MeshLibrary::resolve(const std::string& name) const {
  const std::string pkg = "package://pilsim/";
  std::string rel = name.rfind(pkg, 0) == 0 ? name.substr(pkg.size()) : name;
  if (std::filesystem::path(rel).is_absolute()) return rel;
  return (std::filesystem::path(root_) / rel).string();
}

const std::vector<Eigen::Vector3d>& MeshLibrary::vertices(const std::string& name) {
  const std::string file = resolve(name);
  if (auto it = vertices_.find(file); it != vertices_.end()) return it->second;
  if (!std::filesystem::exists(file))
    throw MeshError(file +
                    ": mesh not found (regenerate with build/pilsim_mesh_gen assets/meshes)");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw MeshError(file + ": cannot read the mesh (" + importer.GetErrorString() + ")");
  std::vector<Eigen::Vector3d> out;
  // walk the node tree, applying each node's transform
  std::function<void(const aiNode*, const aiMatrix4x4&)> walk = [&](const aiNode* n,
                                                                    const aiMatrix4x4& parent) {
    const aiMatrix4x4 T = parent * n->mTransformation;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[n->mMeshes[i]];
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = T * m->mVertices[v];
        out.emplace_back(p.x, p.y, p.z);
      }
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c) walk(n->mChildren[c], T);
  };
  walk(scene->mRootNode, aiMatrix4x4());
  if (out.size() < 4) throw MeshError(file + ": the mesh has fewer than 4 vertices");
  return vertices_.emplace(file, std::move(out)).first->second;
}

btConvexHullShape* MeshLibrary::hull(const std::string& name, const Eigen::Vector3d& scale) {
  const std::string key = resolve(name) + "|" + std::to_string(scale.x()) + "," +
                          std::to_string(scale.y()) + "," + std::to_string(scale.z());
  if (auto it = hull_by_key_.find(key); it != hull_by_key_.end()) return it->second;
  const auto& verts = vertices(name);
  // a raw hull of every vertex, then reduced to its hull points (fewer for contact queries)
  btConvexHullShape raw;
  for (const auto& v : verts)
    raw.addPoint(btVector3(btScalar(v.x() * scale.x()), btScalar(v.y() * scale.y()),
                           btScalar(v.z() * scale.z())),
                 false);
  // without a margin, or the reduced hull would grow by it (Bullet's default is 4 cm)
  raw.setMargin(0);
  raw.recalcLocalAabb();
  btShapeHull reduced(&raw);
  reduced.buildHull(0);
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < reduced.numVertices(); ++i)
    shape->addPoint(reduced.getVertexPointer()[i], false);
  shape->recalcLocalAabb();
  shape->setMargin(btScalar(0.002));
  btConvexHullShape* p = shape.get();
  hulls_.push_back(std::move(shape));
  hull_by_key_[key] = p;
  return p;
}

}  // namespace sim
