// ADC transfer function at every code boundary, clamps, and sample records.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/adc.h"

namespace hw = skinsim::hardware_models;

TEST(Adc, EveryBoundaryOfTheEightBitQuantiser) {
  const hw::Adc adc(hw::AdcParams{});
  const double lsb = 5.0 / 256.0;
  EXPECT_DOUBLE_EQ(adc.lsb_v(), lsb);
  EXPECT_EQ(adc.max_code(), 255);
  for (int k = 0; k < 255; ++k) {
    const double edge = (k + 0.5) * lsb;  // boundary between codes k and k+1
    EXPECT_EQ(adc.code(std::nextafter(edge, 0.0)), k) << k;
    EXPECT_EQ(adc.code(edge), k + 1) << k;
    EXPECT_EQ(adc.code(k * lsb), k) << k;
  }
  EXPECT_EQ(adc.code(-1.0), 0);
  EXPECT_EQ(adc.code(0.0), 0);
  EXPECT_EQ(adc.code(5.0), 255);
  EXPECT_EQ(adc.code(7.0), 255);
  EXPECT_EQ(adc.code(254.5 * lsb), 255);
  EXPECT_THROW((void)adc.code(std::nan("")), skinsim::InputError);
}

TEST(Adc, SampleRecordsErrorInCounts) {
  const hw::Adc adc(hw::AdcParams{});
  const hw::AdcSample s = adc.sample(skinsim::SimTime::us(100), 2, 7, 3.0, 3.0 - 3 * adc.lsb_v());
  EXPECT_EQ(s.ready, skinsim::SimTime::us(110));
  EXPECT_NEAR(s.error_counts, 3.0, 1e-9);
  EXPECT_EQ(s.code - s.settled_code, 3);
  EXPECT_EQ(s.module, 2);
  EXPECT_EQ(s.pair, 7);
}

TEST(Adc, BadParams) {
  EXPECT_THROW(hw::Adc({0, 5.0, 1e-5}), skinsim::InternalError);
  EXPECT_THROW(hw::Adc({8, 0.0, 1e-5}), skinsim::InternalError);
  EXPECT_THROW(hw::Adc({8, 5.0, 0.0}), skinsim::InternalError);
  // Senscon reads one byte: 8 bits at the most (hardware_models::kMaxAdcBits).
  EXPECT_THROW(hw::Adc({9, 5.0, 1e-5}), skinsim::InternalError);
  const hw::Adc six({6, 5.0, 1e-5});
  EXPECT_EQ(six.max_code(), 63);
}
