// The envelope tables' disk cache (table_cache.h): its folder, that its key names the
// table code's version, that a damaged file is rebuilt and not trusted, and that the
// --no-cache switch builds fresh tables without touching the cache.
#include "skinsim/hardware_models/table_cache.h"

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

#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver.h"

#include "cache_test_files.h"

namespace fs = std::filesystem;
namespace hm = skinsim::hardware_models;
namespace env = skinsim::hardware_models::envelope;

namespace {

using skinsim::testing::slurp;
using skinsim::testing::spit;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}
bool same_table(const env::EnvelopeTables& a, const env::EnvelopeTables& b) {
  return a.lock_threshold_a == b.lock_threshold_a && same_bits(a.pulse_grid_a, b.pulse_grid_a) &&
         same_bits(a.ambient_grid_a, b.ambient_grid_a) && same_bits(a.v1_rise_v, b.v1_rise_v) &&
         same_bits(a.v2_rise_v, b.v2_rise_v);
}

env::EnvelopeTables small_table() {
  env::EnvelopeTables t;
  t.lock_threshold_a = 3.0000000000000004e-8;
  t.pulse_grid_a = {0.0, 3e-8, 6e-8};
  t.ambient_grid_a = {0.0, 1e-6};
  t.v1_rise_v = {0.0, 0.1, 1.0 / 3.0, -0.0, 0.05, 0.2};
  t.v2_rise_v = {0.0, 0.2, 2.0 / 3.0, 1e-300, 0.1, 0.4};
  return t;
}

fs::path temp_dir(const std::string& name) {
  return skinsim::testing::temp_dir("skinsim-cache-test", name);
}

}  // namespace

TEST(TableCache, FolderIsSkinsimCacheDirElseXdgCacheHomeElseHomeCache) {
  EXPECT_EQ(env::table_cache_dir("/a/b", "/x", "/h"), fs::path("/a/b"));
  EXPECT_EQ(env::table_cache_dir("", "/x", "/h"), fs::path());  // set but empty: no cache
  EXPECT_EQ(env::table_cache_dir(nullptr, "/x", "/h"), fs::path("/x/skinsim"));
  // A relative XDG_CACHE_HOME is invalid (XDG base directory spec) and ignored.
  EXPECT_EQ(env::table_cache_dir(nullptr, "rel", "/h"), fs::path("/h/.cache/skinsim"));
  EXPECT_EQ(env::table_cache_dir(nullptr, "", "/h"), fs::path("/h/.cache/skinsim"));
  EXPECT_EQ(env::table_cache_dir(nullptr, nullptr, "/h"), fs::path("/h/.cache/skinsim"));
  EXPECT_EQ(env::table_cache_dir(nullptr, nullptr, nullptr), fs::path());
  EXPECT_EQ(env::table_cache_dir(nullptr, nullptr, ""), fs::path());
}

TEST(TableCache, KeyAndFileNameChangeWithTheCodeVersionAndTheParameters) {
  const hm::ReceiverParams p;
  const hm::ModuleParams m;
  const std::string now = env::table_cache_key(p, m);
  EXPECT_EQ(now, env::table_cache_key(p, m, env::kTablesCodeVersion));
  const std::string older = env::table_cache_key(p, m, env::kTablesCodeVersion - 1);
  const std::string newer = env::table_cache_key(p, m, env::kTablesCodeVersion + 1);
  EXPECT_NE(now, older);
  EXPECT_NE(now, newer);
  EXPECT_NE(env::table_cache_file_name(now), env::table_cache_file_name(older));
  EXPECT_NE(env::table_cache_file_name(now), env::table_cache_file_name(newer));
  hm::ReceiverParams q = p;
  q.rel_tol = std::nextafter(q.rel_tol, 1.0);  // one bit of one parameter
  EXPECT_NE(env::table_cache_key(q, m), now);
  hm::ModuleParams m2 = m;
  m2.f0_hz += 1.0;
  EXPECT_NE(env::table_cache_key(p, m2), now);
}

TEST(TableCache, FileRoundTripsEveryBitAndRefusesAnotherKey) {
  const fs::path f = temp_dir("roundtrip") / "t.txt";
  const env::EnvelopeTables t = small_table();
  ASSERT_TRUE(env::write_table_file(f, "key-a", t));
  env::EnvelopeTables r;
  ASSERT_TRUE(env::read_table_file(f, "key-a", r));
  EXPECT_TRUE(same_table(t, r));
  EXPECT_FALSE(env::read_table_file(f, "key-b", r));
  EXPECT_FALSE(env::read_table_file(f, "key-", r));  // a prefix of the stored key
  EXPECT_FALSE(env::read_table_file(f.parent_path() / "absent.txt", "key-a", r));
}

TEST(TableCache, DamagedFilesAreRefused) {
  const fs::path dir = temp_dir("damaged");
  const fs::path f = dir / "t.txt";
  ASSERT_TRUE(env::write_table_file(f, "k", small_table()));
  const std::string good = slurp(f);
  env::EnvelopeTables r;
  auto refused = [&](const std::string& text) {
    spit(f, text);
    return !env::read_table_file(f, "k", r);
  };
  // One digit of one number changed: still a well-formed table, caught by the checksum.
  std::string digit = good;
  const std::size_t at = digit.find("0.33333");
  ASSERT_NE(at, std::string::npos);
  digit[at + 3] = '4';
  EXPECT_TRUE(refused(digit));
  EXPECT_TRUE(refused(good.substr(0, good.size() / 2)));         // truncated
  EXPECT_TRUE(refused(good.substr(0, good.rfind("checksum"))));  // no checksum line
  EXPECT_TRUE(refused(good + "0.5\n"));                          // trailing data
  EXPECT_TRUE(refused(""));
  EXPECT_TRUE(refused(std::string(4096, '\0')));
  EXPECT_FALSE(refused(good));  // and the intact file is still read
  // Correctly checksummed but impossible tables: a non-finite value, a wrong count.
  env::EnvelopeTables bad = small_table();
  bad.v2_rise_v[1] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(env::write_table_file(f, "k", bad));
  EXPECT_FALSE(env::read_table_file(f, "k", r));
  bad = small_table();
  bad.v1_rise_v.pop_back();
  ASSERT_TRUE(env::write_table_file(f, "k", bad));
  EXPECT_FALSE(env::read_table_file(f, "k", r));
  bad = small_table();
  bad.ambient_grid_a = {1e-6, 0.0};  // not increasing
  ASSERT_TRUE(env::write_table_file(f, "k", bad));
  EXPECT_FALSE(env::read_table_file(f, "k", r));
}

// load_tables through the cache, with real circuit-built tables (loose tolerances: the
// test is about the cache, not the tables' accuracy).
class LoadTablesCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("load");
    ::setenv("SKINSIM_CACHE_DIR", dir_.c_str(), 1);
    // 10x looser than the defaults (rel 1e-3 made CVODE diverge at an ambient the grid's
    // refinement probes: a NumericalError, as it should be).
    p_.rel_tol = 1e-4;
    p_.abs_tol = 1e-6;
    p_ = hm::with_calibrated_gain(p_, m_);
    file_ = env::tables_cache_file(p_, m_);
    key_ = env::tables_cache_key(p_, m_);
  }
  fs::path dir_, file_;
  std::string key_;
  hm::ModuleParams m_;
  hm::ReceiverParams p_;
};

TEST_F(LoadTablesCache, WritesReadsRebuildsDamagedFilesAndNoCacheBuildsFresh) {
  ASSERT_EQ(file_.parent_path(), dir_);
  ASSERT_EQ(file_.filename(), env::table_cache_file_name(key_));
  ASSERT_FALSE(fs::exists(file_));
  const auto fresh = env::load_tables(p_, m_);  // built, then written
  ASSERT_TRUE(fs::exists(file_));
  env::EnvelopeTables stored;
  ASSERT_TRUE(env::read_table_file(file_, key_, stored));
  EXPECT_TRUE(same_table(stored, *fresh));

  // A well-formed table of other values under the right key is what the cache returns...
  env::EnvelopeTables planted = *fresh;
  for (double& v : planted.v1_rise_v) v += 0.125;
  ASSERT_TRUE(env::write_table_file(file_, key_, planted));
  EXPECT_TRUE(same_table(*env::load_tables(p_, m_), planted));
  // ... and --no-cache ignores it: a fresh build, bit for bit, and the file left alone.
  {
    const env::TableCacheScope off(false);
    EXPECT_FALSE(env::table_cache_enabled());
    EXPECT_TRUE(same_table(*env::load_tables(p_, m_), *fresh));
  }
  EXPECT_TRUE(env::table_cache_enabled());
  ASSERT_TRUE(env::read_table_file(file_, key_, stored));
  EXPECT_TRUE(same_table(stored, planted));

  // The planted file with one digit changed fails its checksum: rebuilt, and rewritten.
  std::string text = slurp(file_);
  const std::size_t at = text.find_last_of("123456789", text.rfind("checksum") - 2);
  ASSERT_NE(at, std::string::npos);
  text[at] = text[at] == '9' ? '8' : static_cast<char>(text[at] + 1);
  spit(file_, text);
  EXPECT_TRUE(same_table(*env::load_tables(p_, m_), *fresh));
  ASSERT_TRUE(env::read_table_file(file_, key_, stored));
  EXPECT_TRUE(same_table(stored, *fresh));

  // A well-formed file of the older table code under this name (as after a hash
  // collision) is not read either.
  const std::string older = env::tables_cache_key(p_, m_, env::kTablesCodeVersion - 1);
  ASSERT_NE(older, key_);
  ASSERT_TRUE(env::write_table_file(file_, older, planted));
  EXPECT_TRUE(same_table(*env::load_tables(p_, m_), *fresh));
}

TEST_F(LoadTablesCache, IcFourFieldsArePartOfTheKeyBecauseTheTablesDependOnThem) {
  // IC4's low-pass carriers are CVODE states: a different gain moves the step sizes and
  // with them the means the table holds. So its table is its own, not the other's.
  hm::ReceiverParams q = p_;
  q.out_gain *= 2.0;
  ASSERT_NE(env::tables_cache_key(q, m_), key_);
  const auto a = env::load_tables(p_, m_);
  const auto b = env::load_tables(q, m_);  // with a in the cache
  env::EnvelopeTables b_fresh;
  {
    const env::TableCacheScope off(false);
    b_fresh = *env::load_tables(q, m_);
  }
  EXPECT_TRUE(same_table(*b, b_fresh));
  EXPECT_FALSE(same_table(*a, *b));  // the dependence itself (else the key need not hold it)
}
