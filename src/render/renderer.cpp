#include "render/renderer.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "render/gl.h"
#include "render/gl_object.h"
#include "render/targets.h"

namespace render {
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw RenderError(file + ": cannot read the shader");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

GLuint compile(GLenum type, const std::string& file) {
  const std::string src = read_text(file);
  const char* p = src.c_str();
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError(file + ": does not compile: " + log);
  }
  return s;
}

Eigen::Matrix4f light_view_projection(const Light& L) {
  const Eigen::Vector3d d = L.direction.normalized();
  const Eigen::Vector3d eye = L.scene_centre - d * (2.0 * L.scene_radius);
  Eigen::Vector3d x = d.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = x.cross(-d);  // up in the light's image
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = x.transpose();
  V.block<1, 3>(1, 0) = y.transpose();
  V.block<1, 3>(2, 0) = d.transpose() * -1.0;  // the light looks down its -z
  V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * eye;
  const double r = L.scene_radius, n = 0.1, f = 4.0 * L.scene_radius;
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  P(0, 0) = 1.0 / r;
  P(1, 1) = 1.0 / r;
  P(2, 2) = -2.0 / (f - n);
  P(2, 3) = -(f + n) / (f - n);
  return (P * V).cast<float>();
}

struct Vertex {
  float p[3];
  float n[3];
};

}  // namespace

struct Renderer::Program {
  GLuint id = 0;
  std::map<std::string, GLint> locations;
  Program(const std::string& dir, const std::string& name) {
    const std::string vs = dir + "/" + name + ".vert", fs_ = dir + "/" + name + ".frag";
    GLuint v = compile(GL_VERTEX_SHADER, vs);
    GLuint f = 0;
    try {
      f = compile(GL_FRAGMENT_SHADER, fs_);
    } catch (...) {
      glDeleteShader(v);
      throw;
    }
    id = glCreateProgram();
    glAttachShader(id, v);
    glAttachShader(id, f);
    glLinkProgram(id);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[4096];
      glGetProgramInfoLog(id, sizeof log, nullptr, log);
      glDeleteProgram(id);
      throw RenderError(vs + " + " + fs_ + ": do not link: " + log);
    }
  }
  ~Program() { glDeleteProgram(id); }
  GLint at(const std::string& u) {
    auto it = locations.find(u);
    if (it == locations.end()) it = locations.emplace(u, glGetUniformLocation(id, u.c_str())).first;
    return it->second;
  }
  void set(const std::string& u, const Eigen::Matrix4f& m) {
    glUniformMatrix4fv(at(u), 1, GL_FALSE, m.data());
  }
  void set(const std::string& u, const Eigen::Matrix3f& m) {
    glUniformMatrix3fv(at(u), 1, GL_FALSE, m.data());
  }
  void set(const std::string& u, const Eigen::Vector3d& v) {
    glUniform3f(at(u), static_cast<float>(v.x()), static_cast<float>(v.y()),
                static_cast<float>(v.z()));
  }
  void set(const std::string& u, float x) { glUniform1f(at(u), x); }
  void set_int(const std::string& u, int x) { glUniform1i(at(u), x); }
  void set_uint(const std::string& u, unsigned x) { glUniform1ui(at(u), x); }
};

struct Renderer::Part {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  Eigen::Vector3d colour{0.6, 0.6, 0.6};
  double roughness = 0.6;
  bool skin = false;  // of the material "skin": Body::skin recolours it
};

struct Renderer::Mesh {
  std::vector<Part> parts;
  double radius = 0;  // the farthest vertex from the mesh's origin (for the draw order)
  ~Mesh() {
    for (Part& p : parts) {
      glDeleteVertexArrays(1, &p.vao);
      glDeleteBuffers(1, &p.vbo);
      glDeleteBuffers(1, &p.ebo);
    }
  }
  void add(const std::vector<Vertex>& v, const std::vector<unsigned>& idx,
           const Eigen::Vector3d& colour, double roughness, bool skin = false) {
    for (const Vertex& x : v)
      radius = std::max(radius, Eigen::Vector3d(x.p[0], x.p[1], x.p[2]).norm());
    Part p;
    p.colour = colour;
    p.roughness = roughness;
    p.skin = skin;
    p.count = static_cast<GLsizei>(idx.size());
    glGenVertexArrays(1, &p.vao);
    glBindVertexArray(p.vao);
    glGenBuffers(1, &p.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &p.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)),
                 idx.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, p)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, n)));
    glBindVertexArray(0);
    parts.push_back(p);
  }
};

namespace {

void box_mesh(std::vector<Vertex>& v, std::vector<unsigned>& idx) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const auto base = static_cast<unsigned>(v.size());
      for (int k = 0; k < 4; ++k) {
        Vertex x{};
        x.p[axis] = 0.5f * static_cast<float>(sign);
        x.p[a] = (k == 1 || k == 2) ? 0.5f : -0.5f;
        x.p[b] = (k >= 2) ? 0.5f : -0.5f;
        x.n[axis] = static_cast<float>(sign);
        v.push_back(x);
      }
      // counter-clockwise seen from outside (the shader tells front from back by it)
      if (sign > 0)
        for (unsigned t : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + t);
      else
        for (unsigned t : {0u, 2u, 1u, 0u, 3u, 2u}) idx.push_back(base + t);
    }
  }
}

void sphere_mesh(std::vector<Vertex>& v, std::vector<unsigned>& idx, int n = 24) {
  for (int i = 0; i <= n; ++i) {
    const double th = M_PI * i / n;
    for (int j = 0; j <= 2 * n; ++j) {
      const double ph = M_PI * j / n;
      const Eigen::Vector3d d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      Vertex x{};
      for (int k = 0; k < 3; ++k) {
        x.p[k] = static_cast<float>(0.5 * d[k]);
        x.n[k] = static_cast<float>(d[k]);
      }
      v.push_back(x);
    }
  }
  const auto row = static_cast<unsigned>(2 * n + 1);
  for (unsigned i = 0; i < static_cast<unsigned>(n); ++i)
    for (unsigned j = 0; j < static_cast<unsigned>(2 * n); ++j) {
      const unsigned a = i * row + j, b = a + row;
      for (unsigned t : {a, b, a + 1, a + 1, b, b + 1}) idx.push_back(t);
    }
}

void cylinder_mesh(std::vector<Vertex>& v, std::vector<unsigned>& idx, int n = 32) {
  for (int j = 0; j <= n; ++j) {
    const double ph = 2 * M_PI * j / n;
    const float c = static_cast<float>(std::cos(ph)), s = static_cast<float>(std::sin(ph));
    for (float z : {-0.5f, 0.5f}) v.push_back(Vertex{{0.5f * c, 0.5f * s, z}, {c, s, 0}});
  }
  for (unsigned j = 0; j < static_cast<unsigned>(n); ++j) {
    const unsigned a = 2 * j;
    for (unsigned t : {a, a + 2, a + 1, a + 1, a + 2, a + 3}) idx.push_back(t);
  }
  for (float z : {-0.5f, 0.5f}) {
    const auto centre = static_cast<unsigned>(v.size());
    v.push_back(Vertex{{0, 0, z}, {0, 0, z * 2}});
    for (int j = 0; j <= n; ++j) {
      const double ph = 2 * M_PI * j / n;
      v.push_back(Vertex{{static_cast<float>(0.5 * std::cos(ph)),
                          static_cast<float>(0.5 * std::sin(ph)), z},
                         {0, 0, z * 2}});
    }
    // counter-clockwise seen from outside: from above for the top, from below for the bottom
    for (unsigned j = 0; j < static_cast<unsigned>(n); ++j) {
      idx.push_back(centre);
      idx.push_back(z > 0 ? centre + 1 + j : centre + 2 + j);
      idx.push_back(z > 0 ? centre + 2 + j : centre + 1 + j);
    }
  }
}

}  // namespace

std::string resolve_mesh(const std::string& asset_root, const std::string& name) {
  const std::string pkg = "package://pilsim/";
  if (name.rfind(pkg, 0) == 0) return (fs::path(asset_root) / name.substr(pkg.size())).string();
  if (fs::path(name).is_absolute()) return name;
  if (name.find('/') == std::string::npos)
    return (fs::path(asset_root) / "assets" / "meshes" / name).string();
  return (fs::path(asset_root) / name).string();
}

std::string find_shader_dir() {
  std::vector<std::string> tried;
  auto ok = [](const fs::path& d) { return fs::exists(d / "scene.vert"); };
  if (const char* env = std::getenv("PILSIM_SHADER_DIR"); env && *env) {
    if (ok(env)) return env;
    throw RenderError(std::string("PILSIM_SHADER_DIR=") + env + ": no scene.vert there");
  }
#ifdef PILSIM_SHADER_INSTALL_DIR
  if (ok(PILSIM_SHADER_INSTALL_DIR)) return PILSIM_SHADER_INSTALL_DIR;
  tried.push_back(PILSIM_SHADER_INSTALL_DIR);
#endif
#ifdef PILSIM_SOURCE_DIR
  if (ok(fs::path(PILSIM_SOURCE_DIR) / "shaders"))
    return (fs::path(PILSIM_SOURCE_DIR) / "shaders").string();
  tried.push_back(std::string(PILSIM_SOURCE_DIR) + "/shaders");
#endif
  std::string msg = "no GLSL programs found; tried:";
  for (const auto& t : tried) msg += " " + t;
  throw RenderError(msg + " (set PILSIM_SHADER_DIR to the shaders/ folder)");
}

struct Renderer::Targets {
  std::vector<OffscreenTarget> images;  // the last drawn first
  std::vector<ShadowMap> shadows;       // the last used first
};

Renderer::Renderer(std::string asset_root, std::string shader_dir, RenderOptions options)
    : asset_root_(std::move(asset_root)), options_(options), targets_(std::make_unique<Targets>()) {
  if (shader_dir.empty()) shader_dir = find_shader_dir();
  scene_ = std::make_unique<Program>(shader_dir, "scene");
  shadow_ = std::make_unique<Program>(shader_dir, "shadow");
  ensure_shadow_map();
}

Renderer::~Renderer() {
  meshes_.clear();
  targets_.reset();
}

void Renderer::ensure_shadow_map() {
  const int S = options_.shadow_map_size;
  front_of(
      targets_->shadows, [S](const ShadowMap& m) { return m.size == S; },
      [S] { return make_shadow_map(S); }, &shadow_maps_made_);
}

int Renderer::shadow_map_texture_size() const {
  GLint bound = 0, side = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, targets_->shadows.front().texture.get());
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &side);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  return side;
}

const Renderer::Mesh& Renderer::mesh(const std::string& name) {
  if (auto it = meshes_.find(name); it != meshes_.end()) return *it->second;
  auto m = std::make_unique<Mesh>();
  std::vector<Vertex> v;
  std::vector<unsigned> idx;
  if (name == "primitive:box") {
    box_mesh(v, idx);
    m->add(v, idx, {0.6, 0.6, 0.6}, 0.7);
  } else if (name == "primitive:sphere") {
    sphere_mesh(v, idx);
    m->add(v, idx, {0.6, 0.6, 0.6}, 0.5);
  } else if (name == "primitive:cylinder") {
    cylinder_mesh(v, idx);
    m->add(v, idx, {0.6, 0.6, 0.6}, 0.5);
  } else if (name.rfind("primitive:", 0) == 0) {
    throw RenderError("mesh \"" + name + "\": unknown primitive (box, sphere, cylinder)");
  } else {
    const std::string file = resolve_mesh(asset_root_, name);
    if (!fs::exists(file))
      throw RenderError(file + ": mesh not found (regenerate with build/pilsim_mesh_gen "
                               "assets/meshes)");
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(
        file, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
                  aiProcess_JoinIdenticalVertices);
    if (!s || !s->mRootNode || s->mNumMeshes == 0)
      throw RenderError(file + ": cannot read the mesh (" + importer.GetErrorString() + ")");
    for (unsigned i = 0; i < s->mNumMeshes; ++i) {
      const aiMesh* am = s->mMeshes[i];
      v.clear();
      idx.clear();
      for (unsigned k = 0; k < am->mNumVertices; ++k) {
        Vertex x{};
        x.p[0] = am->mVertices[k].x;
        x.p[1] = am->mVertices[k].y;
        x.p[2] = am->mVertices[k].z;
        if (am->mNormals) {
          x.n[0] = am->mNormals[k].x;
          x.n[1] = am->mNormals[k].y;
          x.n[2] = am->mNormals[k].z;
        }
        v.push_back(x);
      }
      for (unsigned f = 0; f < am->mNumFaces; ++f)
        if (am->mFaces[f].mNumIndices == 3)
          for (unsigned k = 0; k < 3; ++k) idx.push_back(am->mFaces[f].mIndices[k]);
      Eigen::Vector3d colour(0.6, 0.6, 0.6);
      double roughness = 0.6;
      bool skin = false;
      if (am->mMaterialIndex < s->mNumMaterials) {
        const aiMaterial* mat = s->mMaterials[am->mMaterialIndex];
        skin = std::string(mat->GetName().C_Str()) == "skin";
        aiColor4D c;
        if (mat->Get(AI_MATKEY_BASE_COLOR, c) == aiReturn_SUCCESS ||
            mat->Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS)
          colour = Eigen::Vector3d(c.r, c.g, c.b);
        ai_real r = 0;
        if (mat->Get(AI_MATKEY_ROUGHNESS_FACTOR, r) == aiReturn_SUCCESS) roughness = r;
      }
      if (!idx.empty()) m->add(v, idx, colour, roughness, skin);
    }
  }
  return *meshes_.emplace(name, std::move(m)).first->second;
}

void Renderer::ensure_targets(int width, int height) {
  const bool colour_only = options_.colour_only;
  front_of(
      targets_->images,
      [&](const OffscreenTarget& t) {
        return t.width == width && t.height == height && t.colour_only == colour_only;
      },
      [&] { return make_offscreen_target(width, height, colour_only); }, &targets_made_);
}

int Renderer::drawn_width() const {
  return targets_->images.empty() ? 0 : targets_->images.front().width;
}

int Renderer::drawn_height() const {
  return targets_->images.empty() ? 0 : targets_->images.front().height;
}

namespace {
Eigen::Matrix4f model_matrix(const Body& b) {
  Eigen::Affine3d M = Eigen::Affine3d(b.X_WB.matrix()) * Eigen::Scaling(b.scale);
  return M.matrix().cast<float>();
}
}  // namespace

void Renderer::shadow_pass(const std::vector<Body>& bodies, const Eigen::Matrix4f& light_vp) {
  ShadowMap& map = targets_->shadows.front();
  const int S = map.size;
  // the map depends only on the casters, their poses and the light: a view of an unchanged
  // scene (another camera, the same instant) reuses it
  std::vector<float> key(light_vp.data(), light_vp.data() + 16);
  key.push_back(static_cast<float>(S));
  for (const Body& b : bodies) {
    if (b.unlit || !b.casts_shadow) continue;
    const Mesh* m = &mesh(b.mesh);
    float id[2];
    std::memcpy(id, &m, sizeof m);
    key.insert(key.end(), id, id + 2);
    const Eigen::Matrix4f M = model_matrix(b);
    key.insert(key.end(), M.data(), M.data() + 16);
  }
  if (key == map.drawn_from) {
    ++shadow_reused_;
    return;
  }
  map.drawn_from = std::move(key);
  ++shadow_passes_;
  glBindFramebuffer(GL_FRAMEBUFFER, map.fbo.get());
  glViewport(0, 0, S, S);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(shadow_->id);
  shadow_->set("u_light_view_projection", light_vp);
  for (const Body& b : bodies) {
    if (b.unlit || !b.casts_shadow) continue;  // markers cast no shadows, nor does the floor
    shadow_->set("u_model", model_matrix(b));
    for (const Part& p : mesh(b.mesh).parts) {
      glBindVertexArray(p.vao);
      glDrawElements(GL_TRIANGLES, p.count, GL_UNSIGNED_INT, nullptr);
    }
  }
}

std::vector<std::size_t> Renderer::near_to_far(const std::vector<Body>& bodies,
                                               const Camera& camera) {
  // by the farthest a body reaches along the view (its origin's depth plus its mesh's radius,
  // scaled): what is near and small first, the floor and the tables after. The rasterizer
  // tests depth before it shades, so a pixel hidden by what was drawn before is not shaded
  // (llvmpipe skips a block of pixels all of which fail); the picture is the same
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    const double reach = mesh(b.mesh).radius * b.scale.cwiseAbs().maxCoeff();
    order.emplace_back((X_CW * b.X_WB.translation()).z() + reach, i);
  }
  std::stable_sort(order.begin(), order.end());
  std::vector<std::size_t> out;
  out.reserve(order.size());
  for (const auto& [key, i] : order) out.push_back(i);
  return out;
}

void Renderer::draw(const std::vector<Body>& bodies, const Camera& camera, Shading shading) {
  for (const Body& b : bodies) mesh(b.mesh);  // load (and fail) before drawing anything
  ensure_shadow_map();
  ensure_targets(camera.K.width, camera.K.height);
  check_gl("before drawing");
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const bool lit = shading == Shading::lit;
  const Eigen::Matrix4f light_vp = light_view_projection(options_.light);
  if (lit) shadow_pass(bodies, light_vp);

  const OffscreenTarget& t = targets_->images.front();
  const ShadowMap& shadow = targets_->shadows.front();
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  glViewport(0, 0, t.width, t.height);
  const Eigen::Vector3d& bg = options_.background;
  const GLfloat colour[] = {static_cast<float>(bg.x()), static_cast<float>(bg.y()),
                            static_cast<float>(bg.z()), 1.0f};
  const GLfloat zero_f[] = {0, 0, 0, 0};
  const GLuint zero_u[] = {0, 0, 0, 0};
  const GLfloat one = 1.0f;
  glClearBufferfv(GL_COLOR, 0, colour);
  if (!t.colour_only) {
    glClearBufferfv(GL_COLOR, 1, zero_f);
    glClearBufferuiv(GL_COLOR, 2, zero_u);
  }
  glClearBufferfv(GL_DEPTH, 0, &one);

  Program& P = *scene_;
  glUseProgram(P.id);
  P.set("u_view", camera.view_matrix());
  P.set("u_projection", camera.projection_matrix());
  P.set("u_light_view_projection", light_vp);
  P.set("u_light_dir", options_.light.direction.normalized());
  P.set("u_light_colour", options_.light.colour);
  P.set("u_ambient", options_.light.ambient);
  P.set("u_camera_pos", Eigen::Vector3d(camera.X_WC.translation()));
  P.set("u_shadow_texel", 1.0f / static_cast<float>(shadow.size));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow.texture.get());
  P.set_int("u_shadow_map", 0);
  for (const std::size_t i : near_to_far(bodies, camera)) {
    const Body& b = bodies[i];
    const Eigen::Matrix4f M = model_matrix(b);
    P.set("u_model", M);
    P.set("u_normal_matrix", Eigen::Matrix3f(M.block<3, 3>(0, 0).inverse().transpose()));
    P.set_uint("u_instance", static_cast<unsigned>(i + 1));
    P.set_int("u_unlit", b.unlit || !lit ? 1 : 0);
    // a mirroring scale turns the winding, and so front and back, inside out
    glFrontFace(M.block<3, 3>(0, 0).determinant() < 0 ? GL_CW : GL_CCW);
    for (const Part& p : mesh(b.mesh).parts) {
      P.set("u_colour", b.colour ? *b.colour : p.skin && b.skin ? *b.skin : p.colour);
      P.set("u_roughness", static_cast<float>(p.roughness));
      glBindVertexArray(p.vao);
      glDrawElements(GL_TRIANGLES, p.count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
  check_gl("drawing");
}

Frame Renderer::render(const std::vector<Body>& bodies, const Camera& camera, Shading shading) {
  draw(bodies, camera, shading);
  Frame f;
  const OffscreenTarget& t = targets_->images.front();
  const int W = t.width, H = t.height;
  cv::Mat rgba(H, W, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (shading == Shading::lit) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  }
  if (!t.colour_only) {
    f.depth.create(H, W, CV_32FC1);
    f.ids.create(H, W, CV_32SC1);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, W, H, GL_RED, GL_FLOAT, f.depth.data);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, W, H, GL_RED_INTEGER, GL_UNSIGNED_INT, f.ids.data);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("reading the frame back");
  // OpenGL's rows run bottom up
  if (shading == Shading::lit) {
    cv::Mat flipped;
    cv::flip(rgba, flipped, 0);
    cv::cvtColor(flipped, f.rgb, cv::COLOR_RGBA2BGR);
  }
  if (!t.colour_only) {
    cv::flip(f.depth, f.depth, 0);
    cv::flip(f.ids, f.ids, 0);
  }
  f.names.reserve(bodies.size());
  for (const Body& b : bodies) f.names.push_back(b.name);
  return f;
}

void Renderer::blit(int x, int y, int width, int height) const {
  if (targets_->images.empty()) return;  // nothing drawn yet
  const OffscreenTarget& t = targets_->images.front();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo.get());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  // the same size copies pixel for pixel; a reduced image is scaled up with a linear filter
  const GLenum filter = t.width == width && t.height == height ? GL_NEAREST : GL_LINEAR;
  glBlitFramebuffer(0, 0, t.width, t.height, x, y, x + width, y + height, GL_COLOR_BUFFER_BIT,
                    filter);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace render
