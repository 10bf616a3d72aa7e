// Where the obstacles go (see obstacle_sampler.h). Each obstacle draws a shape, then one of
// four placements:
//   reach    (45 %) polar position r in [0.2, 1.1] m, bearing in [-160, 160] deg: within
//            and around the arm's reach (0.87 m to the wrist);
//   base     (15 %) r in [extent + 0.1, extent + 0.45] m: where the upper arm sweeps, which
//            cuts the C-space along theta1 (T enclosed);
//   limits   (20 %) beside the arm (0.02-0.15 m off a point of a link) at a pose within
//            20 deg of a theta1 limit or 25 deg of a theta2 limit;
//   passage  (20 %, reach for the first obstacle) next to an earlier obstacle with a gap
//            of 0.1-0.4 m between their circumscribed circles: the arm (0.12-0.15 m wide)
//            plus twice the following distance (0.127 m) needs about 0.25-0.28 m.
// Every obstacle stays clear of the shoulder (centre at least extent + 0.1 m from it).
#include "skinsim/worlds/obstacle_sampler.h"

#include <cmath>

#include "shapes.h"
#include "skinsim/core/units.h"
#include "skinsim/models/arm_kinematics.h"

namespace skinsim::worlds {
namespace {

using units::deg_to_rad;

struct Spot {
  double x, y;
};

Spot polar(double r, double bearing_deg) {
  return {r * std::cos(deg_to_rad(bearing_deg)), r * std::sin(deg_to_rad(bearing_deg))};
}

// A point beside the arm at a pose near a joint limit.
Spot near_limits(Rng& rng, const models::ArmGeometryParams& a, double extent) {
  double t1 = 0, t2 = 0;
  if (rng.uniform() < 0.5) {
    const double in = rng.uniform(0.0, 20.0);
    t1 = rng.uniform() < 0.5 ? a.theta1_min_deg + in : a.theta1_max_deg - in;
    t2 = rng.uniform(a.theta2_min_deg, a.theta2_max_deg);
  } else {
    const double in = rng.uniform(0.0, 25.0);
    t2 = rng.uniform() < 0.5 ? a.theta2_min_deg + in : a.theta2_max_deg - in;
    t1 = rng.uniform(a.theta1_min_deg, a.theta1_max_deg);
  }
  const models::ArmKinematics kin(a);
  const models::JointAngles q = models::from_degrees(t1, t2);
  const bool fore = rng.uniform() < 0.7;
  const models::LinkBox box = fore ? kin.forearm(q) : kin.upper_arm(q);
  const double s = rng.uniform(0.0, box.length_m);
  const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
  const double off = 0.5 * box.width_m + extent + rng.uniform(0.02, 0.15);
  const Eigen::Vector2d n(-box.axis.y(), box.axis.x());
  const Eigen::Vector2d p = box.start + s * box.axis + side * off * n;
  return {p.x(), p.y()};
}

}  // namespace

double round_decimal(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }

// Shape, placement kind, then the placement's draws, obstacle by obstacle.
std::vector<SampledObstacle> sample_obstacles(Rng& rng, int count,
                                              const models::ArmGeometryParams& arm, double albedo) {
  std::vector<SampledObstacle> out;
  for (int k = 0; k < count; ++k) {
    detail::Shape shape = detail::draw_shape(rng);
    SampledObstacle o;
    o.params = shape.params;
    o.params.name = "o" + std::to_string(k);
    o.params.albedo = albedo;
    o.shape = shape.kind;
    o.extent_m = shape.extent_m;
    const double e = shape.extent_m;
    const double u = rng.uniform();
    Spot at{0, 0};
    if (u < 0.15) {
      o.placement = "base";
      at = polar(rng.uniform(e + 0.1, e + 0.45), rng.uniform(-130.0, 130.0));
    } else if (u < 0.35) {
      o.placement = "limits";
      at = near_limits(rng, arm, e);
    } else if (u < 0.55 && !out.empty()) {
      o.placement = "passage";
      const SampledObstacle& other = out[rng.below(out.size())];
      const double gap = rng.uniform(0.1, 0.4), dir = rng.uniform(0.0, 360.0);
      const Spot d = polar(other.extent_m + e + gap, dir);
      at = {other.params.x_m + d.x, other.params.y_m + d.y};
    } else {
      o.placement = "reach";
      at = polar(rng.uniform(0.2, 1.1), rng.uniform(-160.0, 160.0));
    }
    const double r = std::hypot(at.x, at.y), keep = e + 0.1;
    if (r < keep) {  // off the shoulder, along the same bearing
      const double b = r > 0 ? std::atan2(at.y, at.x) : 0.0;
      at = {keep * std::cos(b), keep * std::sin(b)};
    }
    o.params.x_m = round_decimal(at.x, 10000.0);
    o.params.y_m = round_decimal(at.y, 10000.0);
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace skinsim::worlds
