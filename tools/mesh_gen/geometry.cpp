#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mesh_gen {

namespace {

constexpr double kPi = std::numbers::pi;

// the index a new vertex will get
std::uint32_t next_index(const TriMesh& m) {
  return static_cast<std::uint32_t>(m.positions.size());
}

}  // namespace

void TriMesh::append(const TriMesh& other) {
  const std::uint32_t base = next_index(*this);
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (const auto& t : other.tris) tris.push_back({t[0] + base, t[1] + base, t[2] + base});
}

void Profile::add(const ProfilePoint& p) {
  // a repeated position either continues smoothly (same normal) or opens a hard edge
  if (!strips_.empty() && !strips_.back().empty()) {
    const ProfilePoint& last = strips_.back().back();
    const bool same_place = std::abs(last.r - p.r) < 1e-12 && std::abs(last.z - p.z) < 1e-12;
    if (same_place) {
      if (last.nr * p.nr + last.nz * p.nz > 1.0 - 1e-9) return;
      strips_.emplace_back();
    }
  } else if (strips_.empty()) {
    strips_.emplace_back();
  }
  strips_.back().push_back(p);
}

Profile& Profile::point(double r, double z, double nr, double nz) {
  if (r < 0.0) throw std::invalid_argument("profile point with r < 0");
  const double len = std::hypot(nr, nz);
  if (len <= 0.0) throw std::invalid_argument("profile point with a zero normal");
  add({r, z, nr / len, nz / len});
  return *this;
}

Profile& Profile::line_to(double r, double z) {
  if (strips_.empty() || strips_.back().empty()) {
    throw std::logic_error("Profile::line_to needs a start point");
  }
  const ProfilePoint start = strips_.back().back();
  // outward normal: the direction of travel turned clockwise in the (r, z) plane
  const double dr = r - start.r, dz = z - start.z;
  point(start.r, start.z, dz, -dr);
  point(r, z, dz, -dr);
  return *this;
}

Profile& Profile::arc(double cr, double cz, double radius, double a0, double a1, int steps) {
  if (steps < 1) throw std::invalid_argument("Profile::arc needs at least one step");
  for (int i = 0; i <= steps; ++i) {
    const double a = a0 + (a1 - a0) * static_cast<double>(i) / static_cast<double>(steps);
    const double c = std::cos(a), s = std::sin(a);
    // clamp tiny negative radii at the poles that rounding leaves
    point(std::max(0.0, cr + radius * c), cz + radius * s, c, s);
  }
  return *this;
}

TriMesh lathe(const Profile& profile, int segments) {
  if (segments < 3) throw std::invalid_argument("lathe needs at least 3 segments");
  TriMesh m;
  const auto n = static_cast<std::uint32_t>(segments);
  for (const ProfileStrip& strip : profile.strips()) {
    if (strip.size() < 2) continue;
    // one ring of vertices per profile point, or a single vertex at a pole
    std::vector<std::uint32_t> first;
    std::vector<bool> pole;
    for (const ProfilePoint& p : strip) {
      first.push_back(next_index(m));
      const bool at_pole = p.r < 1e-12;
      pole.push_back(at_pole);
      const std::uint32_t count = at_pole ? 1 : n;
      for (std::uint32_t k = 0; k < count; ++k) {
        const double a = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(segments);
        const double c = std::cos(a), s = std::sin(a);
        m.positions.emplace_back(p.r * c, p.r * s, p.z);
        m.normals.emplace_back(p.nr * c, p.nr * s, p.nz);
      }
    }
    // quads between consecutive rings, one triangle where a ring is a pole
    for (std::size_t i = 0; i + 1 < strip.size(); ++i) {
      if (pole[i] && pole[i + 1]) continue;
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t k1 = (k + 1) % n;
        const std::uint32_t a0 = first[i] + (pole[i] ? 0 : k);
        const std::uint32_t a1 = first[i] + (pole[i] ? 0 : k1);
        const std::uint32_t b0 = first[i + 1] + (pole[i + 1] ? 0 : k);
        const std::uint32_t b1 = first[i + 1] + (pole[i + 1] ? 0 : k1);
        if (!pole[i]) m.tris.push_back({a0, a1, b1});
        if (!pole[i + 1]) m.tris.push_back({a0, b1, b0});
      }
    }
  }
  return m;
}

TriMesh rounded_box(const Eigen::Vector3d& size, double bevel, int bevel_steps) {
  const Eigen::Vector3d h = 0.5 * size;
  if (h.minCoeff() <= 0.0) throw std::invalid_argument("rounded_box with a size <= 0");
  if (bevel < 0.0 || bevel >= h.minCoeff()) {
    throw std::invalid_argument("rounded_box bevel must be >= 0 and below half the smallest size");
  }
  if (bevel > 0.0 && bevel_steps < 1) throw std::invalid_argument("rounded_box bevel_steps < 1");
  const Eigen::Vector3d inner = h - Eigen::Vector3d::Constant(bevel);

  // grid coordinates along each axis: evenly spaced in angle over each quarter round
  std::array<std::vector<double>, 3> coords;
  for (int ax = 0; ax < 3; ++ax) {
    std::vector<double>& c = coords[ax];
    if (bevel == 0.0) {
      c = {-h[ax], h[ax]};
      continue;
    }
    for (int j = bevel_steps; j >= 1; --j) {
      c.push_back(-inner[ax] - bevel * std::tan(0.25 * kPi * j / bevel_steps));
    }
    c.push_back(-inner[ax]);
    c.push_back(inner[ax]);
    for (int j = 1; j <= bevel_steps; ++j) {
      c.push_back(inner[ax] + bevel * std::tan(0.25 * kPi * j / bevel_steps));
    }
  }

  TriMesh m;
  for (int ax = 0; ax < 3; ++ax) {
    for (int sign : {1, -1}) {
      // tangent axes u, v with u x v along the face's outward normal
      int u = (ax + 1) % 3, v = (ax + 2) % 3;
      if (sign < 0) std::swap(u, v);
      const std::vector<double>& cu = coords[u];
      const std::vector<double>& cv = coords[v];
      const std::uint32_t base = next_index(m);
      for (double tv : cv) {
        for (double tu : cu) {
          Eigen::Vector3d q;
          q[ax] = sign * h[ax];
          q[u] = tu;
          q[v] = tv;
          // push the cube point out from the inner box: a plane, a cylinder or a sphere
          if (bevel == 0.0) {
            Eigen::Vector3d n = Eigen::Vector3d::Zero();
            n[ax] = sign;
            m.positions.push_back(q);
            m.normals.push_back(n);
          } else {
            const Eigen::Vector3d c = q.cwiseMax(-inner).cwiseMin(inner);
            const Eigen::Vector3d n = (q - c).normalized();
            m.positions.push_back(c + bevel * n);
            m.normals.push_back(n);
          }
        }
      }
      const auto nu = static_cast<std::uint32_t>(cu.size());
      const auto nv = static_cast<std::uint32_t>(cv.size());
      for (std::uint32_t j = 0; j + 1 < nv; ++j) {
        for (std::uint32_t i = 0; i + 1 < nu; ++i) {
          const std::uint32_t p00 = base + j * nu + i, p10 = p00 + 1;
          const std::uint32_t p01 = p00 + nu, p11 = p01 + 1;
          m.tris.push_back({p00, p10, p11});
          m.tris.push_back({p00, p11, p01});
        }
      }
    }
  }
  return m;
}

TriMesh transformed(const TriMesh& mesh, const Eigen::Affine3d& A) {
  TriMesh out;
  const Eigen::Matrix3d L = A.linear();
  const Eigen::Matrix3d N = L.inverse().transpose();
  out.positions.reserve(mesh.positions.size());
  out.normals.reserve(mesh.normals.size());
  for (const auto& p : mesh.positions) out.positions.push_back(A * p);
  for (const auto& n : mesh.normals) out.normals.push_back((N * n).normalized());
  // a mirroring transform turns the winding inside out: swap two corners back
  const bool mirrored = L.determinant() < 0.0;
  out.tris = mesh.tris;
  if (mirrored) {
    for (auto& t : out.tris) std::swap(t[1], t[2]);
  }
  return out;
}

TriMesh rounded_cylinder(double r, double z0, double z1, double fillet, int segments,
                         int fillet_steps) {
  if (r <= 0.0 || z1 <= z0) throw std::invalid_argument("rounded_cylinder needs r > 0, z1 > z0");
  if (fillet < 0.0 || 2.0 * fillet > z1 - z0 || fillet > r) {
    throw std::invalid_argument("rounded_cylinder fillet too large");
  }
  const int steps = fillet > 0.0 ? fillet_steps : 1;
  Profile p;
  p.point(0.0, z0, 0.0, -1.0).point(r - fillet, z0, 0.0, -1.0);
  p.arc(r - fillet, z0 + fillet, fillet, -0.5 * kPi, 0.0, steps);
  p.point(r, z1 - fillet, 1.0, 0.0);
  p.arc(r - fillet, z1 - fillet, fillet, 0.0, 0.5 * kPi, steps);
  p.point(0.0, z1, 0.0, 1.0);
  return lathe(p, segments);
}

TriMesh capsule(double r, double z0, double z1, int segments) {
  if (r <= 0.0 || z1 < z0) throw std::invalid_argument("capsule needs r > 0, z1 >= z0");
  const int steps = std::max(2, segments / 4);
  Profile p;
  p.arc(0.0, z0, r, -0.5 * kPi, 0.0, steps);
  p.arc(0.0, z1, r, 0.0, 0.5 * kPi, steps);
  return lathe(p, segments);
}

TriMesh sphere(double r, int segments) { return capsule(r, 0.0, 0.0, segments); }

TriMesh hanging_ring(double ri, double ro, double z0, double z1, int segments) {
  if (ri <= 0.0 || ro <= ri || z1 <= z0) {
    throw std::invalid_argument("hanging_ring needs 0 < ri < ro and z0 < z1");
  }
  Profile p;
  p.point(ri, z1, -1.0, 0.0).point(ri, z0, -1.0, 0.0);
  p.point(ri, z0, 0.0, -1.0).point(ro, z0, 0.0, -1.0);
  p.point(ro, z0, 1.0, 0.0).point(ro, z1, 1.0, 0.0);
  return lathe(p, segments);
}

TriMesh disc(double r, double z, bool facing_up, int segments) {
  Profile p;
  if (facing_up) {
    p.point(r, z, 0.0, 1.0).point(0.0, z, 0.0, 1.0);
  } else {
    p.point(0.0, z, 0.0, -1.0).point(r, z, 0.0, -1.0);
  }
  return lathe(p, segments);
}

}  // namespace mesh_gen
