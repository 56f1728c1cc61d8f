// Procedural triangle meshes for the mesh generator: plain data and small builders.
// Everything is in metres, in the frame the caller names; triangles wind counter-clockwise
// seen from outside, so (b - a) x (c - a) points along the outward normal.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace mesh_gen {

// an indexed triangle mesh with one unit normal per vertex
struct TriMesh {
  std::vector<Eigen::Vector3d> positions;          // m
  std::vector<Eigen::Vector3d> normals;            // unit, one per position
  std::vector<std::array<std::uint32_t, 3>> tris;  // indices into positions

  std::size_t num_triangles() const { return tris.size(); }
  // appends another mesh (its indices shifted)
  void append(const TriMesh& other);
};

// one point of a lathe profile in the (r, z) half-plane, with its outward normal there
struct ProfilePoint {
  double r = 0.0, z = 0.0;    // m, r >= 0
  double nr = 0.0, nz = 1.0;  // unit normal in the (r, z) plane
};

// a smoothly shaded run of profile points; a new strip starts a hard edge
using ProfileStrip = std::vector<ProfilePoint>;

// builds lathe profiles. A profile runs from the bottom of the solid, outwards, up and back
// in to the top, so that the outward side is on the right of the direction of travel. A point
// that repeats the last one with another normal starts a new strip (a hard edge); with the
// same normal it is dropped, so that tangent pieces join smoothly.
class Profile {
 public:
  // a point with an explicit normal (nr, nz), normalised here
  Profile& point(double r, double z, double nr, double nz);
  // a straight run from the last point to (r, z), shaded flat with the segment's normal
  Profile& line_to(double r, double z);
  // an arc about (cr, cz) of the given radius from angle a0 to a1 (rad, measured from +r
  // towards +z), in `steps` segments, normals pointing away from the centre
  Profile& arc(double cr, double cz, double radius, double a0, double a1, int steps);

  const std::vector<ProfileStrip>& strips() const { return strips_; }

 private:
  void add(const ProfilePoint& p);
  std::vector<ProfileStrip> strips_;
};

// revolves a profile about +z in `segments` steps (points with r = 0 become poles)
TriMesh lathe(const Profile& profile, int segments);

// a box of the given full sizes centred on the origin, its edges rounded with radius
// `bevel` (0 gives a plain box) using `bevel_steps` segments per quarter round
TriMesh rounded_box(const Eigen::Vector3d& size, double bevel, int bevel_steps);

// applies x -> A x to positions and the matching inverse transpose to normals
TriMesh transformed(const TriMesh& mesh, const Eigen::Affine3d& A);

// common solids (all about +z unless told otherwise)
// a cylinder of radius r from z0 to z1 whose two rim edges are rounded with radius `fillet`
// in `fillet_steps` segments (fillet 0 gives sharp rims)
TriMesh rounded_cylinder(double r, double z0, double z1, double fillet, int segments,
                         int fillet_steps = 2);
// a capsule: a cylinder from z0 to z1 capped by hemispheres centred on z0 and z1
TriMesh capsule(double r, double z0, double z1, int segments);
// a sphere of radius r about the origin
TriMesh sphere(double r, int segments);
// an open tube (inner radius ri, outer ro) from z0 to z1, closed at the bottom by an
// annulus and open at the top (meant to hang under a surface that closes it)
TriMesh hanging_ring(double ri, double ro, double z0, double z1, int segments);
// a flat disc of radius r at height z facing -z (down) or +z (up)
TriMesh disc(double r, double z, bool facing_up, int segments);

}  // namespace mesh_gen
