// The receiver calibration's disk cache (calibration_cache.h): its key names the code's
// version, the parameters and the input; the file round-trips every bit and refuses damage;
// the lock threshold, the IC4 gain and the compiled hardware are bit for bit the same from a
// cold cache, a warm one and `--no-cache`; a stale or corrupt file is ignored and rewritten.
#include "skinsim/hardware_models/calibration_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/table_cache.h"

#include "cache_test_files.h"

namespace fs = std::filesystem;
namespace hm = skinsim::hardware_models;
namespace env = skinsim::hardware_models::envelope;

namespace {

using skinsim::testing::slurp;
using skinsim::testing::spit;
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

fs::path temp_dir(const std::string& name) {
  return skinsim::testing::temp_dir("skinsim-calcache-test", name);
}

// Number of calibration files in `dir`.
int calibration_files(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().rfind("receiver_calibration_", 0) == 0;
  return n;
}

// Loose tolerances: the test is about the cache, not the calibration's accuracy.
hm::ReceiverParams loose() {
  hm::ReceiverParams p;
  p.rel_tol = 1e-3;
  p.abs_tol = 1e-5;
  return p;
}

}  // namespace

TEST(CalibrationCache, KeyChangesWithCodeVersionWhatInputAndEveryParameterBit) {
  const hm::ReceiverParams p;
  const hm::ModuleParams m;
  const std::string now = hm::calibration_cache_key("lock-threshold", p, m, 0.0);
  EXPECT_EQ(now,
            hm::calibration_cache_key("lock-threshold", p, m, 0.0, hm::kCalibrationCodeVersion));
  EXPECT_NE(
      now, hm::calibration_cache_key("lock-threshold", p, m, 0.0, hm::kCalibrationCodeVersion + 1));
  EXPECT_NE(now, hm::calibration_cache_key("out-gain", p, m, 0.0));
  EXPECT_NE(now, hm::calibration_cache_key("lock-threshold", p, m, 1e-300));
  // The circuit code's version is in it too (the tables' version covers the circuit model).
  EXPECT_NE(now.find("circuit-v" + std::to_string(env::kTablesCodeVersion) + ";"),
            std::string::npos);
  hm::ReceiverParams q = p;
  q.calibration_ambient_a = std::nextafter(q.calibration_ambient_a, 1.0);  // one bit
  EXPECT_NE(hm::calibration_cache_key("lock-threshold", q, m, 0.0), now);
  hm::ModuleParams m2 = m;
  m2.f0_hz = std::nextafter(m2.f0_hz, 0.0);
  EXPECT_NE(hm::calibration_cache_key("lock-threshold", p, m2, 0.0), now);
  const char* saved = std::getenv("SKINSIM_CACHE_DIR");
  const std::string saved_dir = saved ? saved : "";
  ::setenv("SKINSIM_CACHE_DIR", "/some/dir", 1);
  EXPECT_EQ(hm::calibration_cache_file(now).parent_path(), fs::path("/some/dir"));
  EXPECT_NE(hm::calibration_cache_file(now),
            hm::calibration_cache_file(hm::calibration_cache_key("out-gain", p, m, 0.0)));
  ::setenv("SKINSIM_CACHE_DIR", "", 1);  // set but empty: no cache
  EXPECT_TRUE(hm::calibration_cache_file(now).empty());
  if (saved)
    ::setenv("SKINSIM_CACHE_DIR", saved_dir.c_str(), 1);
  else
    ::unsetenv("SKINSIM_CACHE_DIR");
}

TEST(CalibrationCache, FileRoundTripsEveryBitAndRefusesDamage) {
  const fs::path f = temp_dir("file") / "c.txt";
  for (double v : {3.0000000000000004e-8, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0,
                   std::numeric_limits<double>::max()}) {
    ASSERT_TRUE(hm::write_calibration_file(f, "k", v));
    double r = 0.0;
    ASSERT_TRUE(hm::read_calibration_file(f, "k", r));
    EXPECT_EQ(bits(r), bits(v));
    EXPECT_FALSE(hm::read_calibration_file(f, "k2", r));
    EXPECT_FALSE(hm::read_calibration_file(f, "", r));
  }
  ASSERT_TRUE(hm::write_calibration_file(f, "k", 1.0 / 3.0));
  const std::string good = slurp(f);
  double r = 0.0;
  auto refused = [&](const std::string& text) {
    spit(f, text);
    return !hm::read_calibration_file(f, "k", r);
  };
  std::string digit = good;
  const std::size_t at = digit.find("0x1.5555");
  ASSERT_NE(at, std::string::npos);
  digit[at + 5] = '6';  // still a number: caught by the checksum
  EXPECT_TRUE(refused(digit));
  EXPECT_TRUE(refused(good.substr(0, good.size() / 2)));
  EXPECT_TRUE(refused(good.substr(0, good.rfind("checksum"))));
  EXPECT_TRUE(refused(""));
  EXPECT_TRUE(refused(std::string(100, '\0')));
  EXPECT_FALSE(refused(good));
  // Correctly checksummed but not a value the calibration can give.
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    ASSERT_TRUE(hm::write_calibration_file(f, "k", bad));
    EXPECT_FALSE(hm::read_calibration_file(f, "k", r)) << bad;
  }
  ASSERT_TRUE(env::write_checksummed_file(f, "k", "0x1p-3 0x1p-3\n"));  // two numbers
  EXPECT_FALSE(hm::read_calibration_file(f, "k", r));
  ASSERT_TRUE(env::write_checksummed_file(f, "k", "0x1p-3"));  // no newline
  EXPECT_FALSE(hm::read_calibration_file(f, "k", r));
}

// The calibration through the cache against the calibration with the cache switched off.
class CalibrationThroughCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("through");
    ::setenv("SKINSIM_CACHE_DIR", dir_.c_str(), 1);
  }
  fs::path dir_;
  hm::ModuleParams m_;
  hm::ReceiverParams p_ = loose();
};

TEST_F(CalibrationThroughCache, LockThresholdAndGainBitIdenticalColdWarmAndNoCache) {
  double fresh_th = 0.0, fresh_gain = 0.0;
  {
    const env::TableCacheScope off(false);
    fresh_th = hm::lock_threshold_photocurrent_a(p_, m_);
    fresh_gain = hm::calibrate_output_gain(p_, 4.0 * fresh_th, m_);
  }
  EXPECT_EQ(calibration_files(dir_), 0);  // --no-cache writes nothing
  const double cold_th = hm::lock_threshold_photocurrent_a(p_, m_);
  EXPECT_EQ(calibration_files(dir_), 1);
  const double cold_gain = hm::calibrate_output_gain(p_, 4.0 * cold_th, m_);
  EXPECT_EQ(calibration_files(dir_), 2);
  EXPECT_EQ(bits(cold_th), bits(fresh_th));
  EXPECT_EQ(bits(cold_gain), bits(fresh_gain));
  EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(p_, m_)), bits(fresh_th));  // warm
  EXPECT_EQ(bits(hm::calibrate_output_gain(p_, 4.0 * fresh_th, m_)), bits(fresh_gain));
  // The IC4 fields do not enter either value, so they share the entries.
  hm::ReceiverParams q = p_;
  q.out_gain = 7.0;
  q.nominal_photocurrent_a = 1e-6;
  EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(q, m_)), bits(fresh_th));
  EXPECT_EQ(calibration_files(dir_), 2);
}

TEST_F(CalibrationThroughCache, PlantedValueIsReadStaleOrCorruptFilesAreRebuilt) {
  const hm::ReceiverParams p = p_;
  const std::string key = hm::calibration_cache_key("lock-threshold", p, m_, 0.0);
  const fs::path file = hm::calibration_cache_file(key);
  ASSERT_EQ(file.parent_path(), dir_);
  const double fresh = hm::lock_threshold_photocurrent_a(p, m_);
  ASSERT_TRUE(fs::exists(file));
  // A well-formed value under the right key is what the cache returns (so it is read) ...
  ASSERT_TRUE(hm::write_calibration_file(file, key, 0.125));
  EXPECT_EQ(hm::lock_threshold_photocurrent_a(p, m_), 0.125);
  // ... and --no-cache ignores it and leaves it alone.
  {
    const env::TableCacheScope off(false);
    EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(p, m_)), bits(fresh));
  }
  double stored = 0.0;
  ASSERT_TRUE(hm::read_calibration_file(file, key, stored));
  EXPECT_EQ(stored, 0.125);
  // Corrupt (one character of the value changed): recomputed and rewritten.
  std::string text = slurp(file);
  const std::size_t at = text.find("0x1p-3");
  ASSERT_NE(at, std::string::npos);
  text[at + 5] = '4';
  spit(file, text);
  EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(p, m_)), bits(fresh));
  ASSERT_TRUE(hm::read_calibration_file(file, key, stored));
  EXPECT_EQ(bits(stored), bits(fresh));
  // Stale: a value written by an older calibration code under this file name (as after a
  // hash collision) is not read either.
  const std::string older =
      hm::calibration_cache_key("lock-threshold", p, m_, 0.0, hm::kCalibrationCodeVersion - 1);
  ASSERT_TRUE(hm::write_calibration_file(file, older, 0.125));
  EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(p, m_)), bits(fresh));
  ASSERT_TRUE(hm::read_calibration_file(file, key, stored));
  EXPECT_EQ(bits(stored), bits(fresh));
  // A truncated file too.
  spit(file, slurp(file).substr(0, 20));
  EXPECT_EQ(bits(hm::lock_threshold_photocurrent_a(p, m_)), bits(fresh));
}

TEST_F(CalibrationThroughCache, CompiledHardwareBitIdenticalColdWarmAndNoCache) {
  hm::HardwareParams hw;
  // The default tolerances: at 10x and 100x looser ones CVODE fails at a point the pulse
  // grids, extended to the modules' light ceilings (module 4: 8192x lock), probe.
  auto compile = [&] { return hm::compile_hardware(hw, {}, hm::Fidelity::kCircuit, 1); };
  hm::HardwareModel fresh = [&] {
    const env::TableCacheScope off(false);
    return compile();
  }();
  const hm::HardwareModel cold = compile(), warm = compile();
  EXPECT_GE(calibration_files(dir_), 2);
  for (const hm::HardwareModel* m : {&cold, &warm}) {
    const hm::OpticsCalibration &a = m->calibration, &b = fresh.calibration;
    EXPECT_EQ(bits(a.lock_threshold_a), bits(b.lock_threshold_a));
    EXPECT_EQ(bits(a.out_gain), bits(b.out_gain));
    EXPECT_EQ(bits(a.responsivity_a), bits(b.responsivity_a));
    EXPECT_EQ(bits(a.receiver.out_gain), bits(b.receiver.out_gain));
    ASSERT_EQ(a.range_table.size(), b.range_table.size());
    for (std::size_t i = 0; i < a.range_table.size(); ++i) {
      EXPECT_EQ(bits(a.range_table[i].vout_v), bits(b.range_table[i].vout_v)) << i;
      EXPECT_EQ(a.range_table[i].code, b.range_table[i].code) << i;
    }
    ASSERT_EQ(m->receivers.size(), fresh.receivers.size());
    for (std::size_t i = 0; i < m->receivers.size(); ++i)
      EXPECT_EQ(bits(m->receivers[i].params.out_gain), bits(fresh.receivers[i].params.out_gain));
  }
}
