// Bad input to the controller: impossible tangent requests are reported, not NaNs; bad
// tables, schedules, maps and parameters throw InputError.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "skinsim/controller/dpp.h"
#include "skinsim/controller/poll_schedule.h"
#include "skinsim/controller/range_conversion.h"
#include "skinsim/controller/sensor_site.h"
#include "skinsim/controller/step_planner.h"
#include "skinsim/controller/tangent.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::controller {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A failed tangent has a reason and zero (finite) vectors.
void expect_failed(const Tangent& t) {
  EXPECT_FALSE(t.ok);
  EXPECT_STRNE(t.reason, "");
  EXPECT_TRUE(t.direction.allFinite());
  EXPECT_TRUE(t.obstacle_normal.allFinite());
  EXPECT_EQ(t.direction, Vector2d::Zero());
}

TEST(BadInput, ImpossibleTangentRequests) {
  const PlannerParams arm;
  // l_d outside the link.
  expect_failed(
      tangent_type2(Vector2d(0.1, 0.2), arm.l1_m, arm.l2_m + 0.01, arm.l2_m, kPi / 2, false));
  expect_failed(tangent_type2(Vector2d(0.1, 0.2), arm.l1_m, -0.01, arm.l2_m, kPi / 2, false));
  expect_failed(tangent_type2(Vector2d(0.1, 0.2), arm.l1_m, 0.2, arm.elbow_tail_m, kPi / 2, true));
  expect_failed(tangent_type1(arm.l1_m + 0.1, arm.l1_m, kPi / 2));
  // NaN input.
  expect_failed(tangent_type2(Vector2d(kNaN, 0.2), arm.l1_m, 0.2, arm.l2_m, kPi / 2, false));
  expect_failed(tangent_type3(Vector2d(0.1, kNaN), arm.l1_m, arm.l2_m, 0.3, false));
  expect_failed(tangent_type1(0.2, arm.l1_m, kNaN));
  // Singular: the contact cannot move off the obstacle (elbow point with cos th2 = 0;
  // shoulder point; straight arm sensing sideways at the wrist with... the row vanishes).
  expect_failed(tangent_type2(Vector2d(0.1, kPi / 2), arm.l1_m, 0.0, arm.l2_m, kPi / 2, false));
  expect_failed(tangent_type1(0.0, arm.l1_m, kPi / 2));
  // A face pair looking along its link has no face side.
  expect_failed(tangent_type2(Vector2d(0.1, 0.2), arm.l1_m, 0.2, arm.l2_m, 0.0, false));
  // Through the dispatcher, via a site.
  expect_failed(contact_tangent(SensorSite{SiteLink::kForearm, 0.5, kPi / 2}, Vector2d(0, 0), arm));
}

TEST(BadInput, TablesSchedulesMaps) {
  // Tables the schema refuses (or a measurement never makes) break invariants.
  EXPECT_THROW(RangeCalibration({}, {}, 0, 0.127), InternalError);
  EXPECT_THROW(RangeCalibration({10, 5}, {0.01, 0.02}, 0, 0.127), InternalError);  // codes down
  EXPECT_THROW(RangeCalibration({5, 10}, {0.02, 0.01}, 0, 0.127), InternalError);  // dist down
  EXPECT_THROW(RangeCalibration({5, 10}, {0.01, kNaN}, 0, 0.127), InternalError);
  EXPECT_THROW(RangeCalibration({5, 10}, {0.2, 0.3}, 0, 0.127), InputError);  // 5 in below
  SensconParams sp;
  sp.poll_order = PollOrder::kCustom;
  sp.custom_order = {0, 1, 2};
  EXPECT_THROW(make_poll_schedule(sp), InternalError);
  sp.custom_order = {5, 1};
  EXPECT_THROW(make_poll_schedule(sp), InternalError);
  sp.custom_order = {1, 1.5};
  EXPECT_THROW(make_poll_schedule(sp), InternalError);
  EXPECT_THROW(select_byte(0, 16), InputError);
  const PlannerParams arm;
  EXPECT_THROW(validate_sensor_map(SensorMap(79), arm), InputError);
  SensorMap map(80, SensorSite{SiteLink::kForearm, 0.2, kPi / 2});
  EXPECT_NO_THROW(validate_sensor_map(map, arm));
  map[7].distance_m = 0.5;
  EXPECT_THROW(validate_sensor_map(map, arm), InputError);
  map[7].distance_m = kNaN;
  EXPECT_THROW(validate_sensor_map(map, arm), InputError);
}

TEST(BadInput, PlannerAndDpp) {
  PlannerParams p;
  const Contact bad{Vector2d(kNaN, 0), 3.0, 0};
  EXPECT_THROW(choose_step(std::span<const Contact>(&bad, 1), LocalDirection::kLeft, p),
               InputError);
  const Contact not_unit{Vector2d(2, 0), 3.0, 0};
  EXPECT_THROW(choose_step(std::span<const Contact>(&not_unit, 1), LocalDirection::kLeft, p),
               InputError);
  EXPECT_THROW(velocity_bytes(Vector2d(kNaN, 0), 10, p), InputError);
  PlannerParams q = p;
  q.limit_sense_deg = 1.0;  // below the follow distance: the schema refuses it
  EXPECT_THROW(Dpp{q}, InternalError);
  const Dpp dpp(p);
  EXPECT_THROW(dpp.start(Vector2d(kNaN, 0), Vector2d(0, 0)), InputError);
  DppState s = dpp.start(Vector2d(0, 0), Vector2d(0.5, 0.5));
  EXPECT_THROW(dpp.update(s, Vector2d(0, kNaN), {}), InputError);
  // A target beyond the joint limits is unreachable at once (limits are known obstacles).
  DppState far = dpp.start(Vector2d(0, 0), Vector2d(0, 3.0));
  EXPECT_EQ(far.mode, DppMode::kUnreachable);
}

}  // namespace
}  // namespace skinsim::controller
