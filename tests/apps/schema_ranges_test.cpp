// The visitor's range is the only range (a sample of the schema's keys): a value just beyond
// either end of a numeric key's declared range is refused with the same FILE:LINE:COL error
// by `skinsim validate`, `run`, `timing` and a study whose base scenario has it, exit 2,
// nothing written. The cases come from scenario::schema_keys(); every one of them runs in
// the long test (schema_ranges_long_test.cpp).
#include <unistd.h>

#include "schema_range_cases.h"
#include "skinsim/scenario/load.h"

namespace skinsim::apps::test {
namespace {

// Every 8th case, from a fixed start: about 50 cases in one minute, the same ones each run.
TEST(SchemaRanges, ASampleOfKeysIsRefusedAlikeByEveryCommand) {
  const std::vector<RangeCase> cases = range_cases();
  ASSERT_GT(cases.size(), 300u);  // both ends of about 200 keys
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("skinsim-ranges-" + std::to_string(getpid()));
  for (std::size_t i = 3; i < cases.size(); i += 8) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    check_case(SKINSIM_EXE, dir, cases[i]);
  }
  std::filesystem::remove_all(dir);
}

// Every case in process (fast): the loader reports the key at the line and column the case
// names, so the commands above are compared at the right place.
TEST(SchemaRanges, EveryCaseIsRefusedAtItsValue) {
  for (const RangeCase& c : range_cases()) {
    const auto r = scenario::load_scenario_from_string(c.yaml, "t.yaml");
    bool found = false;
    for (const auto& d : r.diagnostics)
      found = found || (d.line == c.line && d.col == c.col && d.key_path == c.key);
    EXPECT_TRUE(found) << c.key << "=" << c.value << " at " << c.line << ":" << c.col << "\n"
                       << c.yaml << scenario::format(r.diagnostics);
  }
}

}  // namespace
}  // namespace skinsim::apps::test
