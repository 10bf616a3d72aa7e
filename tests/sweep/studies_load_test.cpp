// Every study kept in studies/ loads without a diagnostic: a renamed scenario key or metric
// breaks this test rather than the study's next user.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "skinsim/sweep/study.h"

namespace skinsim::sweep {
namespace {

TEST(StudiesFolder, EveryStudyLoads) {
  const std::filesystem::path root = std::filesystem::path(SKINSIM_SOURCE_DIR) / "studies";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    const StudyLoadResult r = load_study(f);
    EXPECT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  }
}

}  // namespace
}  // namespace skinsim::sweep
