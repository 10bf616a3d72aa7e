// The output folder rule (output_dir.h) and the single-file rule (check_output_file):
// skinsim writes only where it made the folder or the file may be replaced, and a refusal
// changes nothing on disk.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/output_dir.h"
#include "test_util.h"

namespace tr = skinsim::traces;
namespace fs = std::filesystem;

namespace {
// Every path under `dir` with its contents (files) or "<dir>", sorted: a snapshot.
std::vector<std::string> snapshot(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (e.is_symlink())
      out.push_back(rel + " -> " + fs::read_symlink(e.path()).string());
    else if (e.is_regular_file())
      out.push_back(rel + " = " + tr::read_file(e.path()));
    else
      out.push_back(rel + " <" + (e.is_directory() ? "dir" : "other") + ">");
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Publishes a folder with one file under `rule`.
void publish(const fs::path& dir, const tr::OutputRule& rule, const std::string& content) {
  tr::OutputDir out(dir, rule);
  out.write("summary.json", content);
  out.commit();
}

// The message of the InputError `f` throws ("" if none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const skinsim::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(OutputRule, AUserFolderIsRefusedEvenWithForceAndKeptAsItWas) {
  const auto parent = tr::testing::scratch_dir();
  fs::create_directories(parent / "mine" / "sub");
  tr::write_file_atomic(parent / "mine" / "notes.txt", "precious");
  tr::write_file_atomic(parent / "mine" / "sub" / "data.csv", "1,2\n");
  const auto before = snapshot(parent);
  for (bool force : {false, true}) {
    const std::string why =
        refusal([&] { tr::OutputDir out(parent / "mine", tr::run_output_rule(force)); });
    EXPECT_NE(why.find(parent.string() + "/mine"), std::string::npos) << why;
    EXPECT_NE(why.find("not made by skinsim"), std::string::npos) << why;
  }
  EXPECT_EQ(snapshot(parent), before) << "nothing created, moved or deleted";
}

TEST(OutputRule, NewEmptyAndOwnFoldersAreWrittenWithTheMarker) {
  const auto parent = tr::testing::scratch_dir();
  publish(parent / "new" / "deep", tr::run_output_rule(false), "1");
  EXPECT_EQ(tr::output_marker_command(parent / "new" / "deep"), "run");
  EXPECT_EQ(tr::read_file(parent / "new" / "deep" / tr::kOutputMarker), "skinsim run\n");
  fs::create_directory(parent / "empty");
  publish(parent / "empty", tr::run_output_rule(false), "2");
  publish(parent / "empty", tr::run_output_rule(false), "3");  // its own folder: replaced
  EXPECT_EQ(tr::read_file(parent / "empty" / "summary.json"), "3");
  EXPECT_EQ(tr::list_files(parent / "empty"), std::vector<std::string>{"summary.json"})
      << "list_files leaves the marker out";
}

TEST(OutputRule, AnotherCommandsFolderNeedsForce) {
  const auto parent = tr::testing::scratch_dir();
  publish(parent / "d", tr::timing_output_rule(false), "timing");
  const auto before = snapshot(parent);
  const std::string why =
      refusal([&] { publish(parent / "d", tr::run_output_rule(false), "run"); });
  EXPECT_NE(why.find("made by `skinsim timing`"), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  EXPECT_EQ(snapshot(parent), before);
  publish(parent / "d", tr::run_output_rule(true), "run");
  EXPECT_EQ(tr::output_marker_command(parent / "d"), "run");
  EXPECT_EQ(tr::read_file(parent / "d" / "summary.json"), "run");
}

TEST(OutputRule, AMarkerThatIsNotOursIsNoMarker) {
  const auto parent = tr::testing::scratch_dir();
  fs::create_directory(parent / "d");
  tr::write_file_atomic(parent / "d" / tr::kOutputMarker, "hello\n");
  EXPECT_EQ(tr::output_marker_command(parent / "d"), "");
  EXPECT_FALSE(
      refusal([&] { tr::check_output_dir(parent / "d", tr::run_output_rule(true)); }).empty());
}

TEST(OutputRule, AFolderFromBeforeMarkersIsRecognisedByItsFilesOnly) {
  const auto parent = tr::testing::scratch_dir();
  fs::create_directory(parent / "old");
  for (const char* f : {"summary.json", "scenario.yaml", "planner.csv", "trace.events"})
    tr::write_file_atomic(parent / "old" / f, "x");
  EXPECT_TRUE(
      refusal([&] { tr::check_output_dir(parent / "old", tr::run_output_rule(false)); }).empty());
  // One file a run does not write: not a run folder any more.
  tr::write_file_atomic(parent / "old" / "thesis.tex", "x");
  EXPECT_FALSE(
      refusal([&] { tr::check_output_dir(parent / "old", tr::run_output_rule(false)); }).empty());
  // Without its required files: neither.
  fs::create_directory(parent / "plots");
  tr::write_file_atomic(parent / "plots" / "a.png", "x");
  EXPECT_FALSE(
      refusal([&] { tr::check_output_dir(parent / "plots", tr::run_output_rule(false)); }).empty());
}

TEST(OutputRule, FilesLinksAndDotsAreRefused) {
  const auto parent = tr::testing::scratch_dir();
  tr::write_file_atomic(parent / "file", "x");
  fs::create_directory(parent / "target");
  fs::create_directory_symlink(parent / "target", parent / "link");
  const auto before = snapshot(parent);
  for (const fs::path& p : {parent / "file", parent / "link", parent / ".", parent / "..",
                            fs::path("/"), fs::path(".")}) {
    const std::string why = refusal([&] { tr::OutputDir out(p, tr::run_output_rule(true)); });
    EXPECT_FALSE(why.empty()) << p;
  }
  EXPECT_EQ(snapshot(parent), before);
}

TEST(OutputRule, AFolderThatAppearsDuringTheRunIsNotReplacedAtCommit) {
  const auto parent = tr::testing::scratch_dir();
  tr::OutputDir out(parent / "d", tr::run_output_rule(true));
  out.write("summary.json", "run");
  fs::create_directory(parent / "d");  // the user makes the folder meanwhile
  tr::write_file_atomic(parent / "d" / "mine.txt", "precious");
  EXPECT_THROW(out.commit(), skinsim::InputError);
  EXPECT_EQ(snapshot(parent), std::vector<std::string>({"d <dir>", "d/mine.txt = precious"}))
      << "the user's folder intact, the staging folder gone";
}

TEST(OutputFile, OnlyNewPathsAndRegularFilesAreReplaced) {
  const auto dir = tr::testing::scratch_dir();
  tr::write_file_atomic(dir / "regular.csv", "old");
  tr::write_file_atomic(dir / "regular.csv", "new");
  EXPECT_EQ(tr::read_file(dir / "regular.csv"), "new");
  fs::create_directory(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_symlink(dir / "regular.csv", dir / "link.csv");
  const auto before = snapshot(dir);
  for (const fs::path& p : {dir / "folder", dir / "fifo", dir / "link.csv", dir / "folder/",
                            fs::path("/dev/null"), fs::path("/dev/full")}) {
    const std::string why = refusal([&] { tr::write_file_atomic(p, "x"); });
    EXPECT_FALSE(why.empty()) << p;
    EXPECT_EQ(why.find("not a regular file") == std::string::npos &&
                  why.find("names no file") == std::string::npos,
              false)
        << why;
  }
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(snapshot(dir), before);
}

TEST(OutputFile, ATargetReplacedByAFolderBeforeCommitIsNotOverwritten) {
  const auto dir = tr::testing::scratch_dir();
  tr::AtomicFile f(dir / "out.json");
  f.write("{}");
  fs::create_directory(dir / "out.json");
  EXPECT_THROW(f.commit(), skinsim::InputError);
  EXPECT_TRUE(fs::is_directory(dir / "out.json"));
  EXPECT_EQ(snapshot(dir), std::vector<std::string>{"out.json <dir>"});
}

TEST(OutputRule, FilesAddedToASkinsimFolderAreNotReplacedEvenWithForce) {
  const auto parent = tr::testing::scratch_dir();
  publish(parent / "run", tr::run_output_rule(false), "1");
  fs::create_directory(parent / "run" / "mine");
  tr::write_file_atomic(parent / "run" / "mine" / "notes.txt", "precious");
  const auto before = snapshot(parent);
  for (bool force : {false, true}) {
    const std::string why =
        refusal([&] { publish(parent / "run", tr::run_output_rule(force), "2"); });
    EXPECT_NE(why.find("mine/notes.txt"), std::string::npos) << why;
  }
  EXPECT_EQ(snapshot(parent), before);
  // Leftovers of an interrupted write are the command's own: still replaced.
  fs::remove_all(parent / "run" / "mine");
  tr::write_file_atomic(parent / "run" / "summary.json.tmp-123-0", "half");
  publish(parent / "run", tr::run_output_rule(false), "3");
  EXPECT_EQ(tr::read_file(parent / "run" / "summary.json"), "3");
}
