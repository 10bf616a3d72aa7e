// The schema table (scenario::schema_keys) and the physical bounds it declares: every
// numeric key of the scenario has both ends (a value that validates must simulate, and the
// random-scenario property test draws from these ranges), and the table's values and
// ranges are the loader's: each key's value validates, a value just beyond an end does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/scenario/schema.h"

namespace skinsim::scenario {
namespace {

std::string text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

TEST(SchemaBounds, EveryNumericKeyIsBoundedOnBothSides) {
  const std::set<std::string> unbounded = {"sim.seed"};  // any 63-bit seed
  int numeric = 0;
  for (const SchemaKey& k : schema_keys(Scenario{})) {
    if (k.type != "number" && k.type != "integer" && k.type != "duration") continue;
    ++numeric;
    if (unbounded.count(k.path)) continue;
    EXPECT_TRUE(k.range.min.has_value()) << k.path << " has no lower bound";
    EXPECT_TRUE(k.range.max.has_value()) << k.path << " has no upper bound";
  }
  EXPECT_GT(numeric, 180);  // 197 today: the table is the whole schema
}

TEST(SchemaBounds, DefaultsLieInsideAndJustBeyondTheMaximumIsRefused) {
  int checked = 0;
  for (const SchemaKey& k : schema_keys(Scenario{})) {
    if (k.type != "number" || !k.range.max) continue;
    const Range& r = k.range;
    EXPECT_TRUE(!r.min || k.number > *r.min || (!r.min_exclusive && k.number == *r.min)) << k.path;
    EXPECT_TRUE(k.number < *r.max || (!r.max_exclusive && k.number == *r.max)) << k.path;
    const double beyond = std::abs(*r.max) * 1.5 + 1.0;
    const LoadResult bad = load_defaults({k.path + "=" + text(beyond)});
    ASSERT_FALSE(bad.ok()) << k.path << "=" << beyond << " was accepted";
    EXPECT_EQ(bad.diagnostics.front().key_path, k.path) << format(bad.diagnostics);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

}  // namespace
}  // namespace skinsim::scenario
