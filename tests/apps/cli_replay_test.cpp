// The command line run in-process the way fuzz/cli_fuzz.cpp runs it (cli_harness.h): the
// sandbox rules, the exit codes of a few known commands, the budget's clean stop, and the
// replay of every input the fuzzer kept (fuzz/corpus/cli-crashes/: each once broke a
// property; now each must hold it).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_harness.h"

namespace skinsim::fuzz {
namespace {

Sandbox& sandbox() {
  static Sandbox box(SKINSIM_SOURCE_DIR);
  return box;
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> args;
  EXPECT_TRUE(split_arguments(text, args)) << text;
  return args;
}

TEST(CliHarness, ArgumentsStayInTheSandbox) {
  std::vector<std::string> args;
  EXPECT_TRUE(split_arguments("run\n$S/scenarios/paper/rectangle.yaml\n-o\n$T/o", args));
  EXPECT_EQ(args,
            (std::vector<std::string>{"run", "src/scenarios/paper/rectangle.yaml", "-o", "t/o"}));
  EXPECT_TRUE(split_arguments(std::string("validate\0x.yaml", 15), args));
  EXPECT_EQ(args.size(), 2u);
  for (const char* bad : {"run\n/etc/passwd", "run\n-o\n../x", "run\n--out=/tmp/x", "run\n-o\n~/x",
                          "validate\nsrc/../../x"})
    EXPECT_FALSE(split_arguments(bad, args)) << bad;
}

TEST(CliHarness, ExitCodesOfKnownCommands) {
  std::string err;
  EXPECT_EQ(sandbox().run(words("validate\n$S/scenarios/paper/rectangle.yaml"), 60, err), 0) << err;
  EXPECT_EQ(sandbox().run(words("nosuchcommand"), 60, err), 2);
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(check_outcome(2, err, false), "");
  EXPECT_EQ(sandbox().run(words("validate\n$T/missing.yaml"), 60, err), 2);
  EXPECT_NE(err.find("missing.yaml"), std::string::npos) << err;
  EXPECT_NE(check_outcome(2, "", false), "");
  EXPECT_NE(check_outcome(3, "skinsim: internal error: x", false), "");
  EXPECT_NE(check_outcome(255, "", false), "");
}

// The forced sim.max_time reaches a run: its summary says 0.05 s were simulated.
TEST(CliHarness, RunsAreShort) {
  std::string err;
  const int rc = sandbox().run(
      words("run\n$S/scenarios/paper/rectangle.yaml\n-o\n$T/o\n-q\n--no-plot"), 120, err);
  EXPECT_TRUE(rc == 0 || rc == 1) << rc << " " << err;
  std::ifstream in(sandbox().root() / "t/o/summary.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"sim_time_s\": 0.05"), std::string::npos)
      << text.str().substr(0, 600);
}

// A command over its wall-clock budget stops through the SIGINT path: 130, nothing left.
TEST(CliHarness, TheBudgetStopsACommandCleanly) {
  std::string err;
  const int rc =
      sandbox().run(words("timing\n$S/scenarios/paper/rectangle.yaml\n-o\n$T/timing\n--runs\n"
                          "100\n--sim-time\n2 s\n--threads\n1\n-q"),
                    0.5, err);
  EXPECT_EQ(rc, 130) << err;
  EXPECT_TRUE(sandbox().stopped_by_budget());
  EXPECT_EQ(check_outcome(rc, err, true), "");
  EXPECT_FALSE(std::filesystem::exists(sandbox().root() / "t/timing"));
  EXPECT_EQ(interrupt_signal(), 0);  // reset for the next input
}

TEST(CliHarness, KeptFuzzerInputsHoldTheProperties) {
  const fs::path dir = fs::path(SKINSIM_SOURCE_DIR) / "fuzz/corpus/cli-crashes";
  int replayed = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    std::vector<std::string> args;
    if (!split_arguments(bytes.str(), args)) continue;
    std::string err;
    const int rc = sandbox().run(args, 10, err);
    EXPECT_EQ(check_outcome(rc, err, sandbox().stopped_by_budget()), "") << entry.path();
    ++replayed;
  }
  std::printf("replayed %d kept fuzzer inputs\n", replayed);
}

}  // namespace
}  // namespace skinsim::fuzz
