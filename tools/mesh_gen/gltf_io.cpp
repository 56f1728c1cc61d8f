#include "gltf_io.h"

#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace mesh_gen {

namespace {

aiVector3D to_ai(const Eigen::Vector3d& v) {
  return {static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z())};
}

aiMaterial* to_ai(const Material& m) {
  auto* mat = new aiMaterial();
  const aiString name(m.name);
  mat->AddProperty(&name, AI_MATKEY_NAME);
  // the glTF exporter takes base colour first and falls back to diffuse; set both
  const aiColor4D colour(static_cast<ai_real>(m.colour.x()), static_cast<ai_real>(m.colour.y()),
                         static_cast<ai_real>(m.colour.z()), 1.0f);
  mat->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  mat->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  const auto roughness = static_cast<ai_real>(m.roughness);
  const auto metallic = static_cast<ai_real>(m.metallic);
  mat->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  mat->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  return mat;
}

aiMesh* to_ai(const std::string& name, const TriMesh& t, unsigned material) {
  auto* mesh = new aiMesh();
  mesh->mName = aiString(name);
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = material;
  // vertices with their normals
  mesh->mNumVertices = static_cast<unsigned>(t.positions.size());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  mesh->mNormals = new aiVector3D[mesh->mNumVertices];
  for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
    mesh->mVertices[i] = to_ai(t.positions[i]);
    mesh->mNormals[i] = to_ai(t.normals[i]);
  }
  // triangles
  mesh->mNumFaces = static_cast<unsigned>(t.tris.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{t.tris[f][0], t.tris[f][1], t.tris[f][2]};
  }
  return mesh;
}

// one node named as the asset, holding one mesh and one material per part
std::unique_ptr<aiScene> to_scene(const MeshAsset& asset) {
  auto scene = std::make_unique<aiScene>();
  const auto n = static_cast<unsigned>(asset.parts.size());
  scene->mRootNode = new aiNode(asset.name);
  scene->mNumMaterials = n;
  scene->mMaterials = new aiMaterial*[n];
  scene->mNumMeshes = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mRootNode->mNumMeshes = n;
  scene->mRootNode->mMeshes = new unsigned[n];
  for (unsigned i = 0; i < n; ++i) {
    const Part& part = asset.parts[i];
    scene->mMaterials[i] = to_ai(part.material);
    // the glTF exporter merges a node's meshes into one, named after the first
    scene->mMeshes[i] = to_ai(asset.name, part.mesh, i);
    scene->mRootNode->mMeshes[i] = i;
  }
  return scene;
}

// the axis-aligned bounds of every vertex under `node`, in the file's root frame
void grow_bounds(const aiScene& s, const aiNode& node, const aiMatrix4x4& X_RP,
                 Eigen::AlignedBox3d& box) {
  const aiMatrix4x4 X_RN = X_RP * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& m = *s.mMeshes[node.mMeshes[i]];
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D p = X_RN * m.mVertices[v];
      box.extend(Eigen::Vector3d(p.x, p.y, p.z));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) grow_bounds(s, *node.mChildren[c], X_RN, box);
}

bool has_node(const aiNode& node, const std::string& name) {
  if (name == node.mName.C_Str()) return true;
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (has_node(*node.mChildren[c], name)) return true;
  }
  return false;
}

bool close(const aiColor4D& a, const Eigen::Vector3d& b) {
  return std::abs(a.r - b.x()) < 1e-4 && std::abs(a.g - b.y()) < 1e-4 &&
         std::abs(a.b - b.z()) < 1e-4;
}

}  // namespace

void write_asset(const MeshAsset& asset, const std::filesystem::path& file) {
  const std::unique_ptr<aiScene> scene = to_scene(asset);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), kExportFormat, file.string()) != aiReturn_SUCCESS) {
    throw std::runtime_error("cannot write " + file.string() + ": " + exporter.GetErrorString());
  }
}

std::string verify_asset(const MeshAsset& asset, const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  if (s == nullptr) return std::string("assimp cannot load it: ") + importer.GetErrorString();
  if (s->mNumMeshes == 0) return "no meshes";
  if (!has_node(*s->mRootNode, asset.name)) return "no node named " + asset.name;

  // every mesh has normals and a material with a base colour that the generator used
  std::ostringstream err;
  std::size_t tris = 0;
  for (unsigned i = 0; i < s->mNumMeshes; ++i) {
    const aiMesh& m = *s->mMeshes[i];
    tris += m.mNumFaces;
    if (!m.HasNormals()) err << "mesh " << i << " has no normals; ";
    if (m.mMaterialIndex >= s->mNumMaterials) {
      err << "mesh " << i << " has no material; ";
      continue;
    }
    aiColor4D c;
    if (s->mMaterials[m.mMaterialIndex]->Get(AI_MATKEY_BASE_COLOR, c) != aiReturn_SUCCESS) {
      err << "mesh " << i << ": material without a base colour; ";
      continue;
    }
    bool known = false;
    for (const Part& p : asset.parts) known = known || close(c, p.material.colour);
    if (!known) err << "mesh " << i << ": base colour not one the generator used; ";
  }

  // the same triangles in the same place as generated
  if (tris != asset.num_triangles()) {
    err << tris << " triangles, generated " << asset.num_triangles() << "; ";
  }
  Eigen::AlignedBox3d loaded, made;
  grow_bounds(*s, *s->mRootNode, aiMatrix4x4(), loaded);
  for (const Part& p : asset.parts) {
    for (const auto& v : p.mesh.positions) made.extend(v);
  }
  const double gap = std::max((loaded.min() - made.min()).cwiseAbs().maxCoeff(),
                              (loaded.max() - made.max()).cwiseAbs().maxCoeff());
  if (!(gap < 1e-5)) err << "bounds differ from the generated ones by " << gap << " m; ";
  return err.str();
}

}  // namespace mesh_gen
