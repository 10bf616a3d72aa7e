// Cost table: look-up, errors, ns rounding, and the poll budget against hand arithmetic.
#include <gtest/gtest.h>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/cpu_cost.h"

namespace hw = skinsim::hardware_models;
using skinsim::SimTime;

TEST(CpuCost, LooksUpDefaultTable) {
  const hw::CostModel m(hw::HardwareParams{}.costs);
  EXPECT_EQ(m.cost("port_write").best, SimTime::us(2));
  EXPECT_EQ(m.cost("port_write").worst, SimTime::us(3));
  EXPECT_EQ(m.cost("planner_step").worst, SimTime::us(1100));
  EXPECT_TRUE(m.has("tangent"));
  EXPECT_FALSE(m.has("fft"));
}

TEST(CpuCost, UnknownOpIsInputErrorNamingKnownOps) {
  const hw::CostModel m(hw::HardwareParams{}.costs);
  try {
    (void)m.cost("fft");
    FAIL() << "no error";
  } catch (const skinsim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fft"), std::string::npos);
    EXPECT_NE(what.find("port_read"), std::string::npos);
  }
  EXPECT_THROW((void)m.cost_of({"tangent*x"}), skinsim::InputError);
  EXPECT_THROW((void)m.cost_of({"tangent*-1"}), skinsim::InputError);
  EXPECT_THROW((void)m.cost_of({"nothing*2"}), skinsim::InputError);
}

TEST(CpuCost, BadTablesRejected) {
  // Tables the schema refuses break the model's invariants.
  EXPECT_THROW(hw::CostModel({{"a", 2e-6, 1e-6}}), skinsim::InternalError);
  EXPECT_THROW(hw::CostModel({{"a", -1e-6, 1e-6}}), skinsim::InternalError);
  EXPECT_THROW(hw::CostModel({{"a", 1e-6, 1e-6}, {"a", 1e-6, 2e-6}}), skinsim::InternalError);
  EXPECT_THROW(hw::CostModel({{"", 1e-6, 1e-6}}), skinsim::InternalError);
}

TEST(CpuCost, RoundingContainsTheRealInterval) {
  // 1.5 ns: best rounds down, worst up; exact decimal values stay exact.
  EXPECT_EQ(hw::cost_seconds_to_time(1.5e-9, false), SimTime::ns(1));
  EXPECT_EQ(hw::cost_seconds_to_time(1.5e-9, true), SimTime::ns(2));
  for (int k = 1; k < 5000; k += 7) {
    const double s = k * 1e-7;  // not exactly representable in binary
    EXPECT_EQ(hw::cost_seconds_to_time(s, true).count_ns(), k * 100);
    EXPECT_EQ(hw::cost_seconds_to_time(s, false).count_ns(), k * 100);
  }
}

TEST(CpuCost, SequenceWithCounts) {
  const hw::CostModel m(hw::HardwareParams{}.costs);
  const hw::OpCost c = m.cost_of({"port_write*3", "tangent", "tangent*0"});
  EXPECT_EQ(c.best, SimTime::us(2 * 3 + 90));
  EXPECT_EQ(c.worst, SimTime::us(3 * 3 + 140));
}

TEST(CpuCost, PollBudgetMatchesHandArithmetic) {
  const hw::CostModel m(hw::HardwareParams{}.costs);
  const hw::PollBudget b = hw::poll_budget(m, 16, 5, 1.25e-3, 10e-6, true);
  // best per address: write 2 + max(1250, 5*90) + 5*(2+10+2+8+3) us
  EXPECT_EQ(b.per_address.best, SimTime::us(2 + 1250 + 5 * 25));
  EXPECT_EQ(b.per_address.worst, SimTime::us(3 + 1250 + 5 * 33));
  EXPECT_EQ(b.poll.best, SimTime::us(16 * 1377));
  EXPECT_EQ(b.poll.worst, SimTime::us(16 * 1418));
  EXPECT_EQ(b.samples, 80);
  EXPECT_EQ(b.cpu_busy.worst, SimTime::us(16 * (3 + 5 * 23 + 5 * 140)));
  // With a short dwell the tangents dominate the overlapped stretch.
  const hw::PollBudget s = hw::poll_budget(m, 16, 5, 100e-6, 10e-6, true);
  EXPECT_EQ(s.per_address.worst, SimTime::us(3 + 700 + 5 * 33));
  const hw::PollBudget serial = hw::poll_budget(m, 16, 5, 1.25e-3, 10e-6, false);
  EXPECT_EQ(serial.per_address.worst, SimTime::us(3 + 1250 + 5 * 33 + 700));
  EXPECT_THROW(hw::poll_budget(hw::CostModel({{"port_write", 1e-6, 1e-6}}), 16, 5, 1e-3, 1e-5),
               skinsim::InputError);
}
