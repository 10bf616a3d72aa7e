// Unknown subcommands named with the closest known one (issue 19 part 5).
#include "command_suggest.h"

#include <gtest/gtest.h>

namespace skinsim::apps {
namespace {

TEST(CommandSuggest, EditDistanceCountsASwapAsOneEdit) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("run", "run"), 0u);
  EXPECT_EQ(edit_distance("rnu", "run"), 1u);  // neighbours swapped
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "view"), 4u);
  EXPECT_EQ(edit_distance("stdy", "study"), 1u);
}

TEST(CommandSuggest, ClosestNameOnlyForLikelyTypos) {
  const std::vector<std::string> names{"run", "study", "show-config", "timing", "trace", "view"};
  EXPECT_EQ(closest_name("rnu", names), "run");
  EXPECT_EQ(closest_name("studdy", names), "study");
  EXPECT_EQ(closest_name("show", names), "show-config");  // the only name it begins
  EXPECT_EQ(closest_name("t", names), "");                // begins two names, too short
  EXPECT_EQ(closest_name("xyz", names), "");
  EXPECT_EQ(closest_name("simulate", names), "");
}

TEST(CommandSuggest, WalksTheSubcommandTree) {
  CLI::App app{"test"};
  app.require_subcommand(1);
  app.add_subcommand("run", "");
  auto* trace = app.add_subcommand("trace", "");
  trace->require_subcommand(1);
  trace->add_subcommand("diff", "");
  trace->add_subcommand("hash", "");
  auto check = [&](std::vector<const char*> argv) {
    argv.insert(argv.begin(), "skinsim");
    return unknown_subcommand(app, static_cast<int>(argv.size()), argv.data());
  };
  EXPECT_FALSE(check({"run", "x.yaml", "-o", "out"}));
  EXPECT_FALSE(check({"--help"}));
  EXPECT_FALSE(check({}));
  EXPECT_FALSE(check({"trace", "diff", "a", "b"}));
  const auto top = check({"rnu", "x.yaml"});
  ASSERT_TRUE(top);
  EXPECT_NE(top->find("skinsim: unknown command 'rnu'; did you mean 'run'?"), std::string::npos)
      << *top;
  const auto nested = check({"trace", "dif", "a", "b"});
  ASSERT_TRUE(nested);
  EXPECT_NE(nested->find("skinsim trace: unknown command 'dif'; did you mean 'diff'?"),
            std::string::npos)
      << *nested;
  const auto none = check({"frobnicate"});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->find("did you mean"), std::string::npos);
  EXPECT_NE(none->find("run, trace"), std::string::npos) << *none;
}

}  // namespace
}  // namespace skinsim::apps
