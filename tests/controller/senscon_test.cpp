// Senscon: poll schedules and select bytes, range conversion, shared-memory register
// semantics, and one byte's record.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "arm_truth.h"
#include "skinsim/controller/poll_schedule.h"
#include "skinsim/controller/range_conversion.h"
#include "skinsim/controller/senscon.h"
#include "skinsim/controller/shared_memory.h"
#include "skinsim/core/error.h"

namespace skinsim::controller {
namespace {

using namespace test;  // NOLINT

TEST(PollSchedule, PairMajorReferenceOrder) {
  const auto s = make_poll_schedule(SensconParams{});
  ASSERT_EQ(s.size(), 80u);
  for (int k = 0; k < 80; ++k) {
    EXPECT_EQ(s[k].pair, k / 5);
    EXPECT_EQ(s[k].module, k % 5);
    EXPECT_EQ(s[k].address_change, k % 5 == 0);  // one dwell per pair address
    // bits 0-3 pair, 4-6 module, 7 start
    EXPECT_EQ(s[k].select_byte, 0x80 + 16 * (k % 5) + k / 5);
  }
  EXPECT_EQ(select_byte(3, 5), 0xB5);
  EXPECT_EQ(select_byte(4, 15, false), 0x4F);
}

TEST(PollSchedule, ModuleMajorAndCustom) {
  SensconParams p;
  p.poll_order = PollOrder::kModuleMajor;
  const auto s = make_poll_schedule(p);
  ASSERT_EQ(s.size(), 80u);
  std::set<int> seen;
  for (int k = 0; k < 80; ++k) {
    EXPECT_EQ(s[k].module, k / 16);
    EXPECT_EQ(s[k].pair, k % 16);
    EXPECT_TRUE(s[k].address_change);
    const SelectFields f = decode_select_byte(s[k].select_byte);
    EXPECT_EQ(f.module, s[k].module);
    EXPECT_EQ(f.pair, s[k].pair);
    EXPECT_TRUE(f.start);
    seen.insert(s[k].select_byte);
  }
  EXPECT_EQ(seen.size(), 80u);
  p.poll_order = PollOrder::kCustom;
  p.custom_order = {4, 15, 0, 15, 2, 3};
  const auto c = make_poll_schedule(p);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].module, 4);
  EXPECT_EQ(c[1].pair, 15);
  EXPECT_TRUE(c[0].address_change);
  EXPECT_FALSE(c[1].address_change);
  EXPECT_TRUE(c[2].address_change);
}

TEST(RangeConversion, MonotoneTableAndThreshold) {
  const RangeCalibration cal({20, 60, 100, 140, 200}, {0.02, 0.05, 0.08, 0.11, 0.16}, 0, 0.127);
  // 0.127 m lies at code 140 + 0.017/0.05 * 60 = 160.4: the last detected code is 160.
  EXPECT_EQ(cal.threshold_code(), 160);
  ASSERT_TRUE(cal.distance_m(160).has_value());
  EXPECT_FALSE(cal.distance_m(161).has_value());
  EXPECT_FALSE(cal.distance_m(255).has_value());
  EXPECT_NEAR(*cal.distance_m(160), 0.11 + 20 * 0.05 / 60, 1e-12);
  EXPECT_DOUBLE_EQ(*cal.distance_m(100), 0.08);
  EXPECT_DOUBLE_EQ(*cal.distance_m(80), 0.065);
  EXPECT_DOUBLE_EQ(*cal.distance_m(0), 0.02);  // closer than the table: its first distance
  double last = 0;
  for (int c = 0; c <= 160; ++c) {
    EXPECT_GE(*cal.distance_m(c), last);
    last = *cal.distance_m(c);
  }
  const RangeCalibration fixed({20, 200}, {0.02, 0.16}, 90, 0.127);
  EXPECT_EQ(fixed.threshold_code(), 90);
  EXPECT_FALSE(fixed.distance_m(91).has_value());
}

TEST(SharedMemory, RegisterSemantics) {
  SharedMemory mem;
  EXPECT_FALSE(mem.read(7).has_value());
  PairRecord a;
  a.code = 10;
  mem.write(7, a, SimTime::ms(1));
  ASSERT_TRUE(mem.read(7).has_value());
  EXPECT_EQ(mem.read(7)->seq, 1u);
  EXPECT_EQ(mem.read(7)->written_at, SimTime::ms(1));
  PairRecord b;
  b.code = 20;
  mem.begin_write(7, b);
  EXPECT_TRUE(mem.write_pending(7));
  EXPECT_EQ(mem.read(7)->code, 10);  // the half-written value is not visible
  mem.commit(7, SimTime::ms(3));
  EXPECT_EQ(mem.read(7)->code, 20);
  EXPECT_EQ(mem.read(7)->seq, 2u);
  EXPECT_EQ(mem.read(7)->written_at, SimTime::ms(3));
  EXPECT_FALSE(mem.read(8).has_value());  // slots are independent
  EXPECT_THROW(mem.read(80), InputError);
}

TEST(Senscon, OneByteToARecord) {
  SensconParams sp;
  const PlannerParams arm;
  SensorMap map(80, SensorSite{SiteLink::kUpperArm, 0.2, kPi / 2});
  map[pair_index(2, 5)] = SensorSite{SiteLink::kForearm, 0.3, kPi / 2};
  const Senscon sc(sp, arm, map, RangeCalibration({20, 200}, {0.02, 0.16}, 0, 0.127));
  const Vector2d th(0.3, 0.7);
  const PollEntry e{2, 5, select_byte(2, 5), true};
  const PairRecord r = sc.process(e, 100, th);
  EXPECT_TRUE(r.sensing);
  EXPECT_DOUBLE_EQ(r.vs_v, 100 * 5.0 / 256);
  EXPECT_NEAR(r.distance_m, 0.02 + 80 * 0.14 / 180, 1e-12);
  EXPECT_EQ(r.type, ContactType::kTypeII);
  ASSERT_TRUE(r.tangent.ok);
  // eq. (7) with l_d = 0.3 m.
  EXPECT_NEAR(r.tangent.direction.y() / r.tangent.direction.x(), -(kL1 / 0.3) * std::cos(0.7) - 1,
              1e-12);
  const PairRecord none = sc.process(e, 250, th);
  EXPECT_FALSE(none.sensing);
  EXPECT_FALSE(none.tangent.ok);
  EXPECT_THROW(sc.process(e, 256, th), InputError);
  SharedMemory mem;
  sc.process_and_write(e, 100, th, SimTime::ms(5), mem);
  EXPECT_EQ(mem.read(pair_index(2, 5))->seq, 1u);
}

}  // namespace
}  // namespace skinsim::controller
