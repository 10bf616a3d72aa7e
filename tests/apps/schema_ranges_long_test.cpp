// Every case of schema_range_cases.h (both ends of every numeric key of the schema) refused
// alike by validate, run, timing and a study; the default suite runs a sample.
#include <unistd.h>

#include "schema_range_cases.h"

namespace skinsim::apps::test {
namespace {

TEST(SchemaRanges, EveryKeyIsRefusedAlikeByEveryCommand) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("skinsim-ranges-all-" + std::to_string(getpid()));
  for (const RangeCase& c : range_cases()) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    check_case(SKINSIM_EXE, dir, c);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skinsim::apps::test
