// Draws a snapshot of a world (bodies with meshes and poses) from a camera into an offscreen
// framebuffer and reads back colour, linear depth and per-pixel instance ids. It knows
// nothing of PIL, the task or Bullet: whoever owns a world turns its snapshot into Bodies.
// Needs a current OpenGL 4.3+ core context (a HeadlessContext, or the viewer's window).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/context.h"

namespace render {

struct Body {
  std::string name;
  // a glTF/assimp file: "x.glb" (in assets/meshes/), "package://pilsim/<path>", an absolute
  // path; or "primitive:box" (unit cube), "primitive:sphere" (unit diameter),
  // "primitive:cylinder" (unit diameter and height, along z), centred on the body frame
  std::string mesh;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Eigen::Vector3d> colour;  // overrides the mesh's material colours
  // overrides the colour of the mesh's parts of the material named "skin" (a user's face)
  std::optional<Eigen::Vector3d> skin;
  bool unlit = false;                     // drawn flat in its colour (markers, rays)
  // in the shadow map: false for what cannot shade anything drawn (the floor under all)
  bool casts_shadow = true;
};

// what a render computes: the lit image with shadows, or only the geometry (depth and ids,
// Frame::rgb left empty; no shadow pass and no shading: for self-filtering masks)
enum class Shading { lit, geometry };

struct Light {
  Eigen::Vector3d direction{-0.35, 0.45, -0.82};  // from the light towards the scene
  Eigen::Vector3d colour{0.95, 0.92, 0.86};
  Eigen::Vector3d ambient{0.32, 0.34, 0.38};
  Eigen::Vector3d scene_centre{0.7, 0.0, 0.8};  // what the shadow map covers
  double scene_radius = 2.2;
};

struct Frame {
  cv::Mat rgb;    // CV_8UC3, OpenCV's BGR order
  cv::Mat depth;  // CV_32FC1, the camera-frame z in metres; 0 where nothing was drawn
  cv::Mat ids;    // CV_32SC1, 0 where nothing was drawn, else 1 + the body's index
  std::vector<std::string> names;  // names[id - 1]
};

struct RenderOptions {
  Light light;
  Eigen::Vector3d background{0.80, 0.83, 0.86};  // sRGB
  // the shadow map's side in texels, 1 to the context's GL_MAX_TEXTURE_SIZE; a change through
  // Renderer::options() takes effect at the next draw. The maps of the last two sizes are
  // kept, each with what it was drawn from, so a change back neither allocates nor redraws
  // an unchanged scene's map. 1024 since issue 16 (2048 before): a software rasterizer's
  // fill rate, 4.3 mm texels over the scene
  int shadow_map_size = 1024;
  // the offscreen image holds the colour alone (no linear depth, no ids): for a window that
  // blits it and never reads them back; render() then returns Frame::rgb only
  bool colour_only = false;
};

class Renderer {
 public:
  // asset_root: the folder that holds assets/ (mesh names resolve against it); shader_dir:
  // where the GLSL programs are ("" = find_shader_dir()). Throws RenderError naming the file,
  // or for a shadow_map_size the context cannot hold; nothing stays allocated in the context
  // when it throws.
  Renderer(std::string asset_root, std::string shader_dir = "", RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // draws and reads back; throws RenderError for a missing or unreadable mesh, a shadow map
  // size the context cannot hold, or an error the GL context reports
  Frame render(const std::vector<Body>& bodies, const Camera& camera,
               Shading shading = Shading::lit);
  // draws into the offscreen framebuffer of the camera's size without reading back; then
  // blit() copies the last drawn image's colour into the framebuffer bound for drawing (the
  // viewer's window) at the given rectangle, scaled (linear filter) when the sizes differ.
  // The framebuffers of the last two sizes drawn are kept (a draw at either allocates nothing)
  void draw(const std::vector<Body>& bodies, const Camera& camera,
            Shading shading = Shading::lit);
  void blit(int x, int y, int width, int height) const;
  // the size of the image the last draw made (0 x 0 before the first)
  int drawn_width() const;
  int drawn_height() const;

  const RenderOptions& options() const { return options_; }
  RenderOptions& options() { return options_; }
  // meshes uploaded so far (each file once)
  int meshes_loaded() const { return static_cast<int>(meshes_.size()); }
  // the side of the shadow map's texture as the GL context holds it (texels)
  int shadow_map_texture_size() const;
  // shadow passes drawn, and those skipped because no caster, the light or the map changed
  // since the last one (the map was still right)
  int shadow_passes() const { return shadow_passes_; }
  int shadow_passes_reused() const { return shadow_reused_; }
  // offscreen framebuffers and shadow maps allocated so far (a size drawn again reuses its own)
  int targets_allocated() const { return targets_made_; }
  int shadow_maps_allocated() const { return shadow_maps_made_; }

 private:
  struct Part;
  struct Mesh;
  struct Program;
  struct Targets;
  const Mesh& mesh(const std::string& name);
  // puts the shadow map of options_.shadow_map_size first (made when it is not kept)
  void ensure_shadow_map();
  // puts the offscreen framebuffer of this size first (made when it is not kept)
  void ensure_targets(int width, int height);
  void shadow_pass(const std::vector<Body>& bodies, const Eigen::Matrix4f& light_vp);
  // the order the scene pass draws the bodies in (indices into bodies)
  std::vector<std::size_t> near_to_far(const std::vector<Body>& bodies, const Camera& camera);
  int shadow_passes_ = 0, shadow_reused_ = 0;
  int targets_made_ = 0, shadow_maps_made_ = 0;

  std::string asset_root_;
  RenderOptions options_;
  std::unique_ptr<Program> scene_, shadow_;
  std::map<std::string, std::unique_ptr<Mesh>> meshes_;
  // the GL objects of the offscreen framebuffers and the shadow maps (owning handles), the
  // last used first (render/targets.h)
  std::unique_ptr<Targets> targets_;
};

// the folder of the GLSL programs: $PILSIM_SHADER_DIR, else the installed share/pilsim/shaders,
// else the source tree's shaders/; throws RenderError naming the folders tried
std::string find_shader_dir();

// the mesh file a Body's mesh name refers to
std::string resolve_mesh(const std::string& asset_root, const std::string& name);

}  // namespace render
