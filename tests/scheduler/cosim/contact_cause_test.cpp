// The dead-zone test of a contact (scheduler/cosim/src/contact_cause.h): the nearest point
// against brute force over the part's boundary, and the beam test against the layout's own
// pair poses (a point straight in front of a pair is seen by it; a point midway between two
// pairs of a face, 1 mm off it, is in no beam).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../../../scheduler/cosim/src/contact_cause.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::cosim {
namespace {

double box_distance(const models::LinkBox& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d n(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d d = p - b.start;
  const double s = d.dot(b.axis), w = d.dot(n);
  const double ds = std::max({0.0, -s, s - b.length_m});
  const double dw = std::max(0.0, std::abs(w) - 0.5 * b.width_m);
  return std::hypot(ds, dw);
}

TEST(ContactCause, NearestPointMatchesBruteForceOverTheBoundary) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double a = std::numbers::pi * u(rng);
    const models::LinkBox box{
        {0.2 * u(rng), 0.2 * u(rng)}, {std::cos(a), std::sin(a)}, 0.3 + 0.2 * u(rng), 0.1};
    models::WorldPart part;
    std::vector<Eigen::Vector2d> boundary;
    const Eigen::Vector2d c(1.0 * u(rng), 1.0 * u(rng));
    if (trial % 3 == 0) {
      part.is_circle = true;
      part.centre_m = c;
      part.radius_m = 0.02 + 0.05 * (1 + u(rng));
      for (int k = 0; k < 20000; ++k) {
        const double t = 2 * std::numbers::pi * k / 20000.0;
        boundary.push_back(c + part.radius_m * Eigen::Vector2d(std::cos(t), std::sin(t)));
      }
    } else {  // a triangle or quadrilateral, counter-clockwise
      const int n = 3 + trial % 2;
      const double r = 0.03 + 0.05 * (1 + u(rng)), a0 = std::numbers::pi * u(rng);
      for (int k = 0; k < n; ++k) {
        const double t = a0 + 2 * std::numbers::pi * k / n;
        part.outline.push_back(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
      }
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < 5000; ++j)
          boundary.push_back(part.outline[k] +
                             (part.outline[(k + 1) % n] - part.outline[k]) * (j / 5000.0));
    }
    double brute = 1e300;
    for (const auto& p : boundary) brute = std::min(brute, box_distance(box, p));
    if (brute == 0) continue;  // overlapping: the nearest point is not defined
    const Eigen::Vector2d p = nearest_point_to_link(part, box);
    EXPECT_NEAR(box_distance(box, p), brute, 2e-5) << "trial " << trial;
  }
}

TEST(ContactCause, APointInFrontOfAPairIsSeenAndOneBetweenPairsCloseToTheFaceIsNot) {
  const scenario::Scenario sc;
  const models::ArmKinematics kin(sc.arm.geometry);
  const hardware_models::SkinLayout layout(sc.hardware.layout, sc.arm.geometry);
  const BeamReach beam{layout.beam_half_angle_rad(), 0.127};
  const models::JointAngles q{0.3, 0.05};  // nearly straight: no other face looks there
  // Two neighbouring pairs in the middle of the forearm's lower face.
  int a = -1, b = -1;
  for (int i = 0; i + 1 < layout.size() && a < 0; ++i) {
    const auto& s = layout.sites()[static_cast<std::size_t>(i)];
    const auto& t = layout.sites()[static_cast<std::size_t>(i + 1)];
    if (s.link == 2 && t.link == 2 && s.face == t.face && s.face == hardware_models::Face::kLower &&
        s.pair == 7)  // mid-face: away from the elbow, where the upper arm's beams reach
      a = i, b = i + 1;
  }
  ASSERT_GE(a, 0);
  const auto pa = layout.pose(kin, q, a), pb = layout.pose(kin, q, b);
  auto circle_at = [](const Eigen::Vector2d& p) {
    models::WorldPart part;
    part.is_circle = true;
    part.centre_m = p;
    part.radius_m = 1e-4;
    return part;
  };
  const std::vector<models::JointAngles> history(5, q);
  // 3 cm straight out from pair a's LED.
  const Eigen::Vector2d n = pa.led.normal.head<2>().normalized();
  const ContactCause seen = contact_cause(
      kin, layout, beam, circle_at(pa.led.position.head<2>() + 0.03 * n), true, history, 1e-3);
  EXPECT_FALSE(seen.dead_zone);
  EXPECT_EQ(seen.seeing_pair, a);  // the first pair in index order whose beam holds it
  EXPECT_DOUBLE_EQ(seen.seen_before_s, 0.0);
  // Midway between the two sites, 1 mm out from the face: outside both 15 deg cones.
  const Eigen::Vector2d mid = 0.5 * (pa.site.position + pb.site.position).head<2>();
  const ContactCause unseen =
      contact_cause(kin, layout, beam, circle_at(mid + 0.001 * n), true, history, 1e-3);
  EXPECT_TRUE(unseen.dead_zone);
  EXPECT_NE(contact_reason(unseen, "o1", true, 0.004).find("dead zone"), std::string::npos);
}

}  // namespace
}  // namespace skinsim::scheduler::cosim
