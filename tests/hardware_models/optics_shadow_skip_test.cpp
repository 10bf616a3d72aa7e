// The shadow casts leave out a link lying behind the detector's plane (Optics::reflected,
// with the culling on). Against the full bundle (culling off: every shadow ray cast against
// every surface), bit for bit, on adversarial cases: detectors on a link's face, just in
// front of it and just inside it (1e-10 .. 3e-5 m: deep enough for the link to block), tilted by
// 1e-12 rad .. 0.5 rad, LEDs shining along the face (grazing shadow rays near the detector's cone
// edge), tiny and large boxes touching the face, floating just above it and far away, rotated
// boxes, and the other link near (at the elbow) where it can block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;

namespace {

// Bitwise equality of two couplings (all fields).
bool same(const hw::Coupling& a, const hw::Coupling& b) {
  return std::memcmp(&a.reflected_per_m2, &b.reflected_per_m2, sizeof(double)) == 0 &&
         std::memcmp(&a.direct_per_m2, &b.direct_per_m2, sizeof(double)) == 0 &&
         a.rays_hit == b.rays_hit && a.rays_counted == b.rays_counted;
}

// A point on a link's +y face (s along the link from its start, h above the face, z up).
Eigen::Vector3d on_face(const md::LinkBox& b, double s, double h, double z) {
  const Eigen::Vector2d across(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d p = b.start + s * b.axis + (0.5 * b.width_m + h) * across;
  return {p.x(), p.y(), z};
}

// The face normal turned by `tilt` rad in the plane and `lift` rad out of it.
Eigen::Vector3d tilted_normal(const md::LinkBox& b, double tilt, double lift) {
  const Eigen::Vector2d across(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d d = std::cos(tilt) * across + std::sin(tilt) * b.axis;
  return Eigen::Vector3d(std::cos(lift) * d.x(), std::cos(lift) * d.y(), std::sin(lift));
}

// A box obstacle centred at the point h above the face at s, side `size`, turned by angle.
md::ObstacleParams box_at(const md::LinkBox& b, double s, double h, double size, double angle_deg,
                          double depth) {
  const Eigen::Vector3d c = on_face(b, s, h + 0.5 * size, 0.0);
  md::ObstacleParams o;
  o.shape = md::ObstacleShape::kBox;
  o.x_m = c.x();
  o.y_m = c.y();
  o.size_x_m = o.size_y_m = size;
  o.angle_deg = angle_deg;
  o.depth_m = depth;
  return o;
}

}  // namespace

TEST(OpticsShadowSkip, LinkBehindTheDetectorMatchesTheFullBundle) {
  const md::ArmGeometryParams arm{};
  const hw::SkinLayoutParams lp{};
  const md::ArmKinematics kin(arm);
  int compared = 0, lit = 0;
  // The default detector, and one seeing nearly a half-space (shadow rays arriving within
  // 0.1 deg of its plane: there the segments' gap to the plane may be too small to skip).
  for (double det_half_angle_deg : {hw::OpticsParams{}.detector_half_angle_deg, 89.9})
    for (const md::JointAngles q :
         {md::JointAngles{0.3, 0.4}, md::JointAngles{0.9, -2.2}, md::JointAngles{-0.4, 2.5}}) {
      const md::LinkBox fore = kin.forearm(q), upper = kin.upper_arm(q);
      for (const md::LinkBox* link : {&fore, &upper}) {
        const double len = link->length_m;
        md::WorldParams wp;
        // Touching the face, floating 0.5 mm and 2 cm above it, tiny and large, turned.
        wp.obstacles.push_back(box_at(*link, 0.45 * len, 0.0, 0.002, 0.0, 0.5));
        wp.obstacles.push_back(box_at(*link, 0.55 * len, 0.0005, 0.0005, 30.0, 0.01));
        wp.obstacles.push_back(box_at(*link, 0.3 * len, 0.02, 0.03, 10.0, 0.2));
        wp.obstacles.push_back(box_at(*link, 0.7 * len, 0.15, 0.2, 45.0, 0.5));
        md::World world(wp, arm);
        world.set_arm_pose(q);
        hw::OpticsParams op;
        op.detector_half_angle_deg = det_half_angle_deg;
        hw::Optics culled{op, lp, 3}, full{op, lp, 3};
        full.set_cone_culling(false);
        for (double det_s : {0.4, 0.5, 0.6})
          for (double det_h : {0.0, 1e-10, -1e-10, 1e-8, -1e-8, -1e-6, -3e-5})
            for (double tilt : {0.0, 1e-12, 1e-6, 0.5})
              for (double lift : {0.0, 0.3}) {
                const hw::OrientedPoint det{on_face(*link, det_s * len, det_h, 0.01),
                                            tilted_normal(*link, tilt, lift)};
                for (double led_s : {0.35, 0.5, 0.65})
                  for (double led_tilt : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
                    const hw::OrientedPoint led{on_face(*link, led_s * len, 0.0, 0.0),
                                                tilted_normal(*link, led_tilt, 0.0)};
                    const hw::Coupling a = culled.coupling(world, led, det);
                    const hw::Coupling b = full.coupling(world, led, det);
                    EXPECT_TRUE(same(a, b))
                        << "det " << det_s << " " << det_h << " " << tilt << " " << lift << " led "
                        << led_s << " " << led_tilt << ": " << a.reflected_per_m2 << " vs "
                        << b.reflected_per_m2 << ", " << a.rays_counted << " vs " << b.rays_counted;
                    ++compared;
                    lit += b.rays_counted > 0;
                  }
              }
      }
    }
  EXPECT_GT(lit, compared / 8);  // many cases do send light over shadow rays
}
