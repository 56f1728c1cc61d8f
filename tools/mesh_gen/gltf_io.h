// Writing assets as binary glTF 2.0 with assimp, and reading them back to check them.
#pragma once

#include <filesystem>
#include <string>

#include "catalogue.h"

namespace mesh_gen {

// the assimp exporter id and the file extension that go with it
inline constexpr const char* kExportFormat = "glb2";
inline constexpr const char* kExtension = ".glb";

// writes `asset` to `file`; throws std::runtime_error with assimp's message on failure
void write_asset(const MeshAsset& asset, const std::filesystem::path& file);

// loads `file` with assimp and compares it with `asset`: at least one mesh, normals on
// every mesh, a material with a base colour on each, a node named as the asset, and the
// same triangle count, bounding box and colours as generated. Returns "" when all hold,
// else what is wrong.
std::string verify_asset(const MeshAsset& asset, const std::filesystem::path& file);

}  // namespace mesh_gen
