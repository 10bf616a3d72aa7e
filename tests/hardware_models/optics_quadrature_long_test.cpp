// Study: coupling error of ray bundles (the product's profile spiral, and the tests' spiral
// and rings of reference_bundles.h, various ray counts) against a converged reference
// (spiral, 4096 rays) on three pose sets: smooth (a large flat face at
// 0.5-6 in, tilted 0/15/30 deg), edges (a face whose edge crosses the beam) and the
// rectangle experiment (its obstacle, all 80 pairs on a 5 deg grid of arm poses out of
// collision). Errors in ADC counts through the calibrated receiver response (each scheme
// calibrates its own responsivity, as a run does). Prints the table of docs/performance.md and
// asserts the properties the recommendation rests on.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "reference_bundles.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace hw = skinsim::hardware_models;
namespace models = skinsim::models;
using skinsim::units::deg_to_rad;
using skinsim::units::in_to_m;

namespace {

struct Scheme {
  std::string bundle;
  int rays, rings;
};

struct Case {
  const models::World* world;
  hw::OrientedPoint led, det;
  int set;  // 0 smooth, 1 edges, 2 rectangle
};

hw::Optics make_optics(const Scheme& s) {
  hw::HardwareParams h;
  h.optics.rays_per_beam = s.rays;
  if (s.bundle == "spiral")
    return hw::Optics(h.optics, h.layout, skinsim::testing::spiral_bundle(s.rays));
  if (s.bundle == "rings")
    return hw::Optics(h.optics, h.layout, skinsim::testing::rings_bundle(s.rays, s.rings));
  return hw::Optics(h.optics, h.layout);  // profile_spiral: the product's
}

// A world with one box obstacle.
models::World box_world(double x, double y, double sx, double sy, double angle_deg) {
  models::WorldParams w;
  models::ObstacleParams o;
  o.shape = models::ObstacleShape::kBox;
  o.x_m = x;
  o.y_m = y;
  o.size_x_m = sx;
  o.size_y_m = sy;
  o.angle_deg = angle_deg;
  o.depth_m = 0.5;
  w.obstacles.push_back(o);
  models::ArmGeometryParams arm;
  return models::World(w, arm);
}

// Settled analog out (V) at a pulse photocurrent: the range table's rows, linear in log I.
double vout_at(const std::vector<hw::ResponseRow>& rows, double i_a) {
  if (i_a <= rows.front().photocurrent_a) return rows.front().vout_v;
  if (i_a >= rows.back().photocurrent_a) return rows.back().vout_v;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (i_a <= rows[k].photocurrent_a) {
      const double x0 = std::log(rows[k - 1].photocurrent_a), x1 = std::log(rows[k].photocurrent_a);
      const double f = (std::log(i_a) - x0) / (x1 - x0);
      return rows[k - 1].vout_v + f * (rows[k].vout_v - rows[k - 1].vout_v);
    }
  return rows.back().vout_v;
}

TEST(OpticsQuadratureStudy, ErrorTable) {
  const hw::HardwareParams h;
  const hw::OpticsCalibration cal = hw::calibrate_optics(h, 0, hw::Fidelity::kEnvelope);
  std::vector<hw::ResponseRow> rows;  // the lit rows (zero light: below the first row)
  for (const auto& r : cal.range_table)
    if (r.photocurrent_a > 0.0) rows.push_back(r);
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.photocurrent_a < b.photocurrent_a; });
  const double count_v = h.adc.vref_v / std::pow(2.0, h.adc.bits);
  const hw::BenchTarget cal_target{in_to_m(h.optics.detection_distance_in),
                                   in_to_m(h.optics.calibration_size_in),
                                   h.optics.calibration_albedo, 0.0, false};

  // Pose sets. The bench pair: LED and detector 6 mm apart on y, facing +x.
  const double gap = h.layout.led_detector_gap_m;
  const hw::OrientedPoint led{{0.0, -0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const hw::OrientedPoint det{{0.0, 0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  std::vector<models::World> worlds;
  worlds.reserve(400);
  std::vector<Case> cases;
  for (double tilt : {0.0, 15.0, 30.0})
    for (double d_in = 0.5; d_in <= 6.0 + 1e-9; d_in += 0.25) {  // 0.5 m face, centred
      const double d = in_to_m(d_in), a = deg_to_rad(tilt);
      worlds.push_back(box_world(d + 0.0005 * std::cos(a), 0.0005 * std::sin(a), 0.001, 0.5, tilt));
      cases.push_back({&worlds.back(), led, det, 0});
    }
  for (double d_in : {1.5, 2.5, 4.0})
    for (int k = 0; k <= 10; ++k) {  // the face's lower edge crosses the beam
      const double d = in_to_m(d_in), span = d * std::tan(deg_to_rad(15.0));
      const double edge = -span + 2.0 * span * k / 10.0;
      worlds.push_back(box_world(d + 0.0005, edge + 0.25, 0.001, 0.5, 0.0));
      cases.push_back({&worlds.back(), led, det, 1});
    }
  worlds.push_back(box_world(0.50, 0.58, 0.14, 0.14, 0.0));  // the rectangle experiment
  models::World& rect = worlds.back();
  const hw::SkinLayout layout(h.layout, models::ArmGeometryParams{});
  std::vector<models::JointAngles> rect_q;
  std::vector<std::size_t> rect_first;
  for (double t1 = -10.0; t1 <= 80.0; t1 += 5.0)
    for (double t2 = -10.0; t2 <= 90.0; t2 += 5.0) {
      const models::JointAngles q{deg_to_rad(t1), deg_to_rad(t2)};
      if (rect.clearance_m(q) < 0.005) continue;
      rect_q.push_back(q);
      rect_first.push_back(cases.size());
      for (const hw::PairPose& p : layout.poses(rect.kinematics(), q))
        cases.push_back({&rect, p.led, p.detector, 2});
    }

  // Photocurrent of every case for a scheme (responsivity calibrated with that scheme).
  auto photocurrents = [&](const Scheme& s) {
    const hw::Optics o = make_optics(s);
    const double resp = cal.lock_threshold_a / hw::bench_coupling(o, h.layout, cal_target).total();
    std::vector<double> out(cases.size());
    std::size_t qi = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (cases[i].set == 2 && qi < rect_first.size() && rect_first[qi] == i)
        rect.set_arm_pose(rect_q[qi++]);
      out[i] =
          resp *
          o.coupling(*cases[i].world, cases[i].led, cases[i].det, models::kRayAll, false).total();
    }
    return out;
  };
  const std::vector<double> ref = photocurrents({"spiral", 4096, 1});

  std::printf(
      "| scheme | rays | set | cases | worst counts | RMS counts | worst rel. | RMS rel. |\n");
  const std::vector<Scheme> schemes = {
      {"spiral", 16, 1},         {"spiral", 24, 1},         {"spiral", 32, 1},
      {"spiral", 64, 1},         {"spiral", 128, 1},        {"spiral", 1024, 1},
      {"rings", 9, 3},           {"rings", 12, 3},          {"rings", 16, 3},
      {"rings", 16, 4},          {"rings", 24, 4},          {"rings", 32, 4},
      {"rings", 32, 5},          {"rings", 48, 5},          {"rings", 64, 6},
      {"profile_spiral", 16, 1}, {"profile_spiral", 24, 1}, {"profile_spiral", 32, 1},
      {"profile_spiral", 48, 1}, {"profile_spiral", 64, 1}, {"spiral", 48, 1}};
  const char* names[3] = {"smooth", "edges", "rectangle"};
  std::vector<std::array<double, 3>> worst_counts;
  for (const Scheme& s : schemes) {
    const std::vector<double> got = photocurrents(s);
    std::array<double, 3> wc{};
    for (int set = 0; set < 3; ++set) {
      double worst = 0, sum2 = 0, worst_rel = 0, sum2_rel = 0;
      int n = 0, n_rel = 0;
      for (std::size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].set != set) continue;
        const double e = std::fabs(vout_at(rows, got[i]) - vout_at(rows, ref[i])) / count_v;
        if (set == 2 && ref[i] == 0.0 && got[i] == 0.0) continue;  // dark pairs: no error
        ++n;
        worst = std::max(worst, e);
        sum2 += e * e;
        if (ref[i] > 1e-3 * cal.lock_threshold_a) {
          const double r = std::fabs(got[i] / ref[i] - 1.0);
          ++n_rel;
          worst_rel = std::max(worst_rel, r);
          sum2_rel += r * r;
        }
      }
      wc[static_cast<std::size_t>(set)] = worst;
      std::printf("| %s | %d%s | %s | %d | %.2f | %.3f | %.4f | %.5f |\n", s.bundle.c_str(), s.rays,
                  s.bundle == "rings" ? (" (" + std::to_string(s.rings) + " rings)").c_str() : "",
                  names[set], n, worst, std::sqrt(sum2 / std::max(1, n)), worst_rel,
                  std::sqrt(sum2_rel / std::max(1, n_rel)));
    }
    worst_counts.push_back(wc);
  }
  // The references agree with each other: 1024-ray spiral within a count of the 4096 one.
  EXPECT_LT(worst_counts[5][0], 1.0);
  EXPECT_LT(worst_counts[5][2], 2.0);
}

}  // namespace
