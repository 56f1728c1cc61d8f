// pilsim_mesh_gen: writes pilsim's own meshes (docs/meshes.md), or checks committed ones.
//   pilsim_mesh_gen OUT_DIR        write every mesh into OUT_DIR
//   pilsim_mesh_gen --check DIR    regenerate into a temporary folder and compare byte for
//                                  byte with DIR; exit 1 if a file differs or is missing
//   pilsim_mesh_gen --verify DIR   load every mesh in DIR with assimp and check it against
//                                  what the generator makes; exit 1 on a problem
#include <stdlib.h>  // mkdtemp

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "catalogue.h"
#include "gltf_io.h"

namespace fs = std::filesystem;
using mesh_gen::MeshAsset;

namespace {

constexpr int kOk = 0, kMismatch = 1, kUsage = 2;

void usage(std::ostream& out) {
  out << "usage: pilsim_mesh_gen OUT_DIR        write every mesh into OUT_DIR\n"
         "       pilsim_mesh_gen --check DIR    compare DIR byte for byte with fresh output\n"
         "       pilsim_mesh_gen --verify DIR   load DIR's meshes back and check them\n";
}

fs::path file_of(const fs::path& dir, const MeshAsset& a) {
  return dir / (a.name + mesh_gen::kExtension);
}

// reads the whole file into `bytes`; false when it cannot be read
bool read_file(const fs::path& p, std::string& bytes) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

int write_all(const std::vector<MeshAsset>& assets, const fs::path& dir, bool quiet) {
  fs::create_directories(dir);
  std::size_t total = 0;
  for (const MeshAsset& a : assets) {
    mesh_gen::write_asset(a, file_of(dir, a));
    total += a.num_triangles();
    if (!quiet)
      std::cout << file_of(dir, a).string() << "  " << a.num_triangles() << " triangles\n";
  }
  if (!quiet) std::cout << assets.size() << " meshes, " << total << " triangles in all\n";
  return kOk;
}

// a fresh temporary folder, removed when this goes out of scope
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "pilsim_mesh_gen.XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a temp folder");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

int check(const std::vector<MeshAsset>& assets, const fs::path& dir) {
  TempDir fresh;
  write_all(assets, fresh.path(), true);
  // every generated file must be in dir with the same bytes
  int bad = 0;
  std::set<std::string> expected;
  for (const MeshAsset& a : assets) {
    const std::string name = file_of({}, a).string();
    expected.insert(name);
    std::string made, committed;
    if (!read_file(file_of(fresh.path(), a), made)) throw std::runtime_error("cannot read " + name);
    if (!fs::exists(file_of(dir, a))) {
      std::cout << "missing: " << name << "\n";
      ++bad;
    } else if (!read_file(file_of(dir, a), committed) || committed != made) {
      std::cout << "differs: " << name << " (" << committed.size() << " bytes, generator makes "
                << made.size() << ")\n";
      ++bad;
    }
  }
  // files the generator does not make are reported, not failed
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() == mesh_gen::kExtension && !expected.count(name)) {
        std::cout << "note: " << name << " is not made by the generator\n";
      }
    }
  }
  if (bad > 0) {
    std::cout << bad << " of " << assets.size() << " meshes in " << dir.string()
              << " do not match the generator; regenerate with: pilsim_mesh_gen " << dir.string()
              << "\n";
    return kMismatch;
  }
  std::cout << "all " << assets.size() << " meshes in " << dir.string() << " match the generator\n";
  return kOk;
}

int verify(const std::vector<MeshAsset>& assets, const fs::path& dir) {
  int bad = 0;
  for (const MeshAsset& a : assets) {
    const fs::path f = file_of(dir, a);
    const std::string problem = fs::exists(f) ? mesh_gen::verify_asset(a, f) : "missing";
    if (!problem.empty()) {
      std::cout << f.filename().string() << ": " << problem << "\n";
      ++bad;
    }
  }
  if (bad > 0) {
    std::cout << bad << " of " << assets.size() << " meshes failed to load back\n";
    return kMismatch;
  }
  std::cout << "all " << assets.size() << " meshes in " << dir.string() << " load back\n";
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    // parse: one folder, optionally after --check or --verify
    if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
      usage(std::cout);
      return kOk;
    }
    const bool flagged = args.size() == 2 && (args[0] == "--check" || args[0] == "--verify");
    const bool plain = args.size() == 1 && !args[0].starts_with("-");
    if (!flagged && !plain) {
      usage(std::cerr);
      return kUsage;
    }
    const std::vector<MeshAsset> assets = mesh_gen::all_meshes();
    if (plain) return write_all(assets, args[0], false);
    if (args[0] == "--check") return check(assets, args[1]);
    return verify(assets, args[1]);
  } catch (const std::exception& e) {
    std::cerr << "pilsim_mesh_gen: " << e.what() << "\n";
    return kUsage;
  }
}
