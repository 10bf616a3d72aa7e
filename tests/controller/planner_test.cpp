// The Planner step: which shared-memory records become contacts, and the command bytes.
#include <gtest/gtest.h>

#include <numbers>

#include "skinsim/controller/planner.h"
#include "skinsim/controller/step_planner.h"
#include "skinsim/controller/tangent.h"

namespace skinsim::controller {
namespace {

using Eigen::Vector2d;

TEST(Planner, ContactsFromMemoryAndBytes) {
  PlannerParams p;  // max record age 0.1 s
  SharedMemory mem;
  const Vector2d th(0.2, 0.5);
  PairRecord good;
  good.sensing = true;
  good.vs_v = 2.5;
  good.tangent = tangent_type2(th, p.l1_m, 0.2, p.l2_m, std::numbers::pi / 2, false);
  ASSERT_TRUE(good.tangent.ok);
  mem.write(3, good, SimTime::ms(100));
  PairRecord far = good;
  far.sensing = false;  // code above the threshold
  mem.write(4, far, SimTime::ms(100));
  PairRecord bad = good;
  bad.tangent = tangent_type2(th, p.l1_m, 1.0, p.l2_m, std::numbers::pi / 2, false);  // l_d > l2
  mem.write(5, bad, SimTime::ms(100));
  mem.write(6, good, SimTime::ms(10));  // 140 ms old at t = 150 ms
  mem.begin_write(7, good);             // not committed
  // peek sees what read returns, without the copy: nothing before the first commit.
  EXPECT_EQ(mem.peek(7), nullptr);
  EXPECT_FALSE(mem.read(7).has_value());
  ASSERT_NE(mem.peek(4), nullptr);
  EXPECT_EQ(mem.peek(4)->seq, mem.read(4)->seq);
  EXPECT_EQ(mem.peek(4)->sensing, false);
  EXPECT_EQ(mem.peek(6)->written_at, SimTime::ms(10));
  const auto c = contacts_from_memory(mem, SimTime::ms(150), p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].id, 3);
  EXPECT_EQ(c[0].normal, good.tangent.obstacle_normal);

  EXPECT_EQ(c[0].lever_m, 0.0);  // a link-2 contact: the look-ahead stays in volts

  // A link-1 contact carries its lever (s sin psi), which scales its look-ahead.
  PairRecord root = good;
  root.type = ContactType::kTypeI;
  root.tangent = tangent_type1(0.1, p.l1_m, std::numbers::pi / 2);
  ASSERT_TRUE(root.tangent.ok);
  mem.write(8, root, SimTime::ms(100));
  const auto c2 = contacts_from_memory(mem, SimTime::ms(150), p);
  ASSERT_EQ(c2.size(), 2u);
  EXPECT_NEAR(c2[1].lever_m, 0.1, 1e-12);
  EXPECT_NEAR(lookahead_v(c2[1], p), p.veto_lookahead_v * 0.1 / p.veto_lever_ref_m, 1e-12);
  EXPECT_EQ(lookahead_v(c2[0], p), p.veto_lookahead_v);

  // Free motion far from T: full speed along the M-line, bytes = round(v / 0.25).
  const Dpp dpp(p);
  DppState st = dpp.start(Vector2d(0, 0), Vector2d(0.6, 0.8));
  const PlannerStep step = planner_step(dpp, st, Vector2d(0, 0), SharedMemory{}, SimTime::ms(1));
  EXPECT_EQ(step.contacts, 0);
  EXPECT_EQ(step.dpp.mode, DppMode::kMoveToTarget);
  EXPECT_EQ(step.bytes.joint1, 48);  // 0.6 * 20 deg/s / 0.25
  EXPECT_EQ(step.bytes.joint2, 64);
}

}  // namespace
}  // namespace skinsim::controller
