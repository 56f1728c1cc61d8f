// PhysicalWorld: a leg put down at a location: let go a little above the table, it is placed
// when Bullet brings it to rest there, lying or standing, and falls otherwise.
#include <cmath>
#include <cstdio>

#include "physical/internal.h"
#include "physical/physical_world.h"

namespace physical {

using namespace detail;

task::Release PhysicalWorld::put_down(int leg) {
  sim_.detach_from_robot();
  run_fingers(kOpenProximal, kOpenDistal, false, -1);
  const Eigen::Isometry3d X = settle(leg, 2.0);
  const auto& sc = sim_.scene();
  const int j = task_.location_target();
  const Eigen::Vector3d goal = sc.location(j);
  const Eigen::Vector3d p = X.translation();
  // at rest on the table: lying (its centre a radius up) or standing (half its length up)
  const bool standing = std::abs(X.linear().col(2).z()) > 0.9;
  const double rest_z = sc.table_height + (standing ? sc.leg_length / 2 : sc.leg_radius);
  const double off = std::hypot(p.x() - goal.x(), p.y() - goal.y());
  if (off <= options_.place_tolerance_m && std::abs(p.z() - rest_z) < 0.01) return {};
  ++outcome_stats_.placements_failed;
  char why[128];
  std::snprintf(why, sizeof why, "placement failed, it came to rest %.0f mm from location %d",
                1000.0 * off, j);
  return where_it_fell(leg, why);
}

}  // namespace physical
